#include "analysis/common/schema_docs.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace smcv::analysis::schema {

namespace {

std::string describe(const Field& f) {
  std::string d = f.meaning;
  if (!f.unit.empty()) d += fmt::format(" [{}]", f.unit);
  if (!f.equation.empty()) d += fmt::format(" ({})", f.equation);
  if (!f.rule_doc.empty()) d += fmt::format("; {}", f.rule_doc);
  return d;
}

nlohmann::json number_schema(const Field& f) {
  nlohmann::json j = {{"type", f.type == Type::kInteger ? "integer" : "number"}};
  auto limit = [&](double v) {
    return f.type == Type::kInteger ? nlohmann::json(static_cast<long long>(v)) : nlohmann::json(v);
  };
  if (f.lo) j[f.lo->strict ? "exclusiveMinimum" : "minimum"] = limit(f.lo->value);
  if (f.hi) j[f.hi->strict ? "exclusiveMaximum" : "maximum"] = limit(f.hi->value);
  return j;
}

nlohmann::json list_of(nlohmann::json item, std::size_t lo, std::size_t hi) {
  nlohmann::json j = {{"type", "array"}, {"items", std::move(item)}, {"minItems", lo}};
  if (hi > 0) j["maxItems"] = hi;
  return j;
}

nlohmann::json section_schema(const Section& s);

nlohmann::json field_schema(const Field& f) {
  nlohmann::json j;
  switch (f.type) {
    case Type::kNumber: j = number_schema(f); break;
    case Type::kInteger: j = number_schema(f); break;
    case Type::kBoolean: j = {{"type", "boolean"}}; break;
    case Type::kText: j = {{"type", "string"}}; break;
    case Type::kName: j = {{"type", "string"}, {"pattern", "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}$"}}; break;
    case Type::kChoice: j = {{"enum", f.choices}}; break;
    case Type::kRange: j = list_of(number_schema(f), 2, 2); break;
    case Type::kNumbers: j = list_of(number_schema(f), f.min_items, f.max_items); break;
    case Type::kEither: j = {{"oneOf", {number_schema(f), list_of(number_schema(f), 2, 2)}}}; break;
    case Type::kMatrix: j = list_of(list_of(number_schema(f), 1, f.max_items), f.min_items, f.max_items); break;
    case Type::kChoiceList:
      j = list_of({{"enum", f.choices}}, f.min_items, f.max_items);
      j["uniqueItems"] = true;
      break;
    case Type::kSection: j = section_schema(*f.section); break;
    case Type::kSectionList: j = list_of(section_schema(*f.section), f.min_items, f.max_items); break;
    case Type::kSectionOrList:
      j = {{"oneOf", {section_schema(*f.section), list_of(section_schema(*f.section), f.max_items, f.max_items)}}};
      break;
    case Type::kFree: j = nlohmann::json::object(); break;
  }
  j["description"] = describe(f);
  if (f.default_value && f.type == Type::kInteger) j["default"] = static_cast<long long>(*f.default_value);
  if (f.default_value && f.type == Type::kNumber) j["default"] = *f.default_value;
  if (f.default_value && f.type == Type::kBoolean) j["default"] = *f.default_value != 0;
  return j;
}

nlohmann::json object_schema(const Section& s, const std::string& variant) {
  nlohmann::json props = nlohmann::json::object(), required = nlohmann::json::array();
  for (const auto& key : s.keys(variant)) {
    const Field& f = *s.find(key);
    props[key] = field_schema(f);
    if (!variant.empty() && key == s.discriminator) props[key] = {{"const", variant}, {"description", describe(f)}};
    if (f.required) required.push_back(key);
  }
  return {{"type", "object"}, {"properties", props}, {"required", required}, {"additionalProperties", false}};
}

nlohmann::json section_schema(const Section& s) {
  nlohmann::json j;
  if (s.discriminator.empty()) {
    j = object_schema(s, "");
  } else {
    nlohmann::json variants = nlohmann::json::array();
    for (const auto& v : s.find(s.discriminator)->choices) variants.push_back(object_schema(s, v));
    j = {{"type", "object"}, {"oneOf", variants}};
  }
  j["description"] = s.title;
  return j;
}

std::string type_text(const Field& f) {
  switch (f.type) {
    case Type::kNumber: return "number";
    case Type::kInteger: return "integer";
    case Type::kBoolean: return "true / false";
    case Type::kText: return "text";
    case Type::kName: return "name";
    case Type::kChoice: return fmt::format("one of {}", fmt::join(f.choices, ", "));
    case Type::kRange: return "[low, high]";
    case Type::kNumbers: {
      const std::string n = f.min_items == f.max_items ? fmt::format("{}", f.min_items)
                                                       : fmt::format("{} to {}", f.min_items, f.max_items);
      return f.items.empty() ? fmt::format("list of {} numbers", n) : fmt::format("list of {} numbers [{}]", n, f.items);
    }
    case Type::kEither: return fmt::format("number or [{}]", f.items.empty() ? "first, second" : f.items);
    case Type::kMatrix: return "matrix (list of rows)";
    case Type::kChoiceList: return fmt::format("list of {} to {} of {}", f.min_items, f.max_items, fmt::join(f.choices, ", "));
    case Type::kSection: return "map, below";
    case Type::kSectionList: return fmt::format("list of {} to {} maps, below", f.min_items, f.max_items);
    case Type::kSectionOrList: return fmt::format("map, or list of {} maps (one per {}), below", f.max_items, f.items);
    case Type::kFree: return "any";
  }
  return "";
}

std::string cell(std::string t) {
  std::string out;
  for (char c : t) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void write_section(std::ostringstream& out, const Section& s, const std::string& path) {
  const bool variants = !s.discriminator.empty();
  out << "\n## `" << (path.empty() ? "top level" : path) << "`\n\n" << s.title << ".";
  if (variants) out << " `" << s.discriminator << "` selects which keys apply (column *for*).";
  out << "\n\n| key | type | unit | default | rule | equation | meaning |" << (variants ? " for |" : "")
      << "\n|---|---|---|---|---|---|---|" << (variants ? "---|" : "") << "\n";
  for (const auto& f : s.fields) {
    std::string rule = f.limits_text();
    if (!f.rule_doc.empty()) rule += (rule.empty() ? "" : "; ") + f.rule_doc;
    out << "| `" << f.key << "` | " << cell(type_text(f)) << " | " << cell(f.unit) << " | "
        << cell(f.required ? "required" : f.default_text()) << " | " << cell(rule) << " | " << cell(f.equation) << " | "
        << cell(f.meaning) << " |";
    if (variants) out << " " << (f.only_for.empty() ? "all" : fmt::format("{}", fmt::join(f.only_for, ", "))) << " |";
    out << "\n";
  }
  if (!s.rules.empty()) {
    out << "\nRules across keys:\n\n";
    for (const auto& r : s.rules) out << "- " << r << "\n";
  }
  for (const auto& f : s.fields)
    if (f.section)
      write_section(out, *f.section, (path.empty() ? "" : path + ".") + f.key + (f.type == Type::kSectionList ? "[]" : ""));
}

}  // namespace

nlohmann::json json_schema(const Section& top, const std::string& kind) {
  nlohmann::json j = section_schema(top);
  j["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  j["title"] = fmt::format("smcverify scenario, kind: {}", kind);
  return j;
}

std::string markdown(const Section& top, const std::string& kind, const std::string& title,
                     const std::vector<std::string>& examples) {
  std::ostringstream out;
  out << "# Scenario reference: `kind: " << kind << "`\n\n" << title << ".\n\n"
      << "Generated from the parameter declarations in the code by `smcverify schema " << kind
      << " --markdown`; do not edit (a test compares this page with the declarations). "
      << "`smcverify schema " << kind << "` writes the same as a JSON Schema for an editor. "
      << "Every map takes only the keys listed, each at most once; a value outside its rule is an error "
      << "(exit 2) naming the key, the value with its unit, the rule and the equation.";
  if (!examples.empty()) {
    out << "\n\nShipped examples:";
    for (const auto& e : examples) out << " [`" << e << "`](../../scenarios/" << e << ")";
  }
  out << "\n";
  write_section(out, top, "");
  return out.str();
}

}  // namespace smcv::analysis::schema
