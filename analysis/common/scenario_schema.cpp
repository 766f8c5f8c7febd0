#include "analysis/common/scenario_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/scenario_file.hpp"
#include "core/errors.hpp"

namespace smcv::analysis::schema {

using core::InvalidParameter;

namespace {

Field make(std::string key, Type type, std::string unit, std::string meaning, std::string equation) {
  Field f;
  f.key = std::move(key);
  f.type = type;
  f.unit = std::move(unit);
  f.meaning = std::move(meaning);
  f.equation = std::move(equation);
  return f;
}

// " (5.57)" for an equation, " (Table 4.3)" for anything else that is not already in parentheses.
std::string eq_suffix(const std::string& eq) {
  if (eq.empty()) return "";
  return eq.front() == '(' ? " " + eq : fmt::format(" ({})", eq);
}

// "a, b or c".
std::string one_of(const std::vector<std::string>& choices) {
  if (choices.size() < 2) return fmt::format("{}", fmt::join(choices, ""));
  return fmt::format("{} or {}", fmt::join(choices.begin(), choices.end() - 1, ", "), choices.back());
}

}  // namespace

std::string with_unit(double v, const std::string& unit) {
  return unit.empty() ? fmt::format("{}", v) : fmt::format("{} {}", v, unit);
}

std::string Limit::text() const { return shown.empty() ? fmt::format("{}", value) : shown; }

std::string Field::limits_text() const {
  if (lo && hi) {
    if (type == Type::kInteger)
      return fmt::format("integer in [{}, {}]", static_cast<long long>(lo->value), static_cast<long long>(hi->value));
    return fmt::format("in {}{}, {}{}", lo->strict ? "(" : "[", lo->text(), hi->text(), hi->strict ? ")" : "]");
  }
  if (lo) return fmt::format("{} {}", lo->strict ? ">" : ">=", lo->text());
  if (hi) return fmt::format("{} {}", hi->strict ? "<" : "<=", hi->text());
  return "";
}

std::string Field::default_text() const {
  if (required) return "";
  if (!default_doc.empty()) return default_doc;
  if (!default_value) return "none";
  if (type == Type::kBoolean) return *default_value != 0 ? "true" : "false";
  return fmt::format("{}", *default_value);
}

Field number(std::string key, std::string unit, std::string meaning, std::string equation) {
  return make(std::move(key), Type::kNumber, std::move(unit), std::move(meaning), std::move(equation));
}
Field integer(std::string key, long long lo, long long hi, std::string meaning, std::string equation) {
  Field f = make(std::move(key), Type::kInteger, "", std::move(meaning), std::move(equation));
  f.lo = Limit{static_cast<double>(lo), false, ""};
  f.hi = Limit{static_cast<double>(hi), false, ""};
  return f;
}
Field boolean(std::string key, std::string meaning, std::string equation) {
  return make(std::move(key), Type::kBoolean, "", std::move(meaning), std::move(equation));
}
Field text(std::string key, std::string meaning) { return make(std::move(key), Type::kText, "", std::move(meaning), ""); }
Field name(std::string key, std::string meaning) { return make(std::move(key), Type::kName, "", std::move(meaning), ""); }
Field choice(std::string key, std::vector<std::string> choices, std::string meaning, std::string equation) {
  Field f = make(std::move(key), Type::kChoice, "", std::move(meaning), std::move(equation));
  f.choices = std::move(choices);
  return f;
}
Field range(std::string key, std::string unit, std::string meaning, std::string equation) {
  return make(std::move(key), Type::kRange, std::move(unit), std::move(meaning), std::move(equation));
}
Field numbers(std::string key, std::size_t lo_n, std::size_t hi_n, std::string unit, std::string meaning,
              std::string equation) {
  Field f = make(std::move(key), Type::kNumbers, std::move(unit), std::move(meaning), std::move(equation));
  return f.count(lo_n, hi_n);
}
Field either(std::string key, std::string unit, std::string meaning, std::string equation) {
  Field f = make(std::move(key), Type::kEither, std::move(unit), std::move(meaning), std::move(equation));
  return f.count(2, 2);
}
Field matrix(std::string key, std::size_t max_rows, std::string meaning, std::string equation) {
  Field f = make(std::move(key), Type::kMatrix, "", std::move(meaning), std::move(equation));
  return f.count(1, max_rows);
}
Field choice_list(std::string key, std::vector<std::string> choices, std::size_t lo_n, std::size_t hi_n,
                  std::string meaning, std::string equation) {
  Field f = make(std::move(key), Type::kChoiceList, "", std::move(meaning), std::move(equation));
  f.choices = std::move(choices);
  return f.count(lo_n, hi_n);
}
Field section(std::string key, const Section& s, std::string meaning) {
  Field f = make(std::move(key), Type::kSection, "", std::move(meaning), "");
  f.section = &s;
  return f;
}
Field section_list(std::string key, const Section& s, std::size_t lo_n, std::size_t hi_n, std::string meaning) {
  Field f = make(std::move(key), Type::kSectionList, "", std::move(meaning), "");
  f.section = &s;
  return f.count(lo_n, hi_n);
}
Field section_or_list(std::string key, const Section& s, std::size_t n, std::string each, std::string meaning) {
  Field f = make(std::move(key), Type::kSectionOrList, "", std::move(meaning), "");
  f.section = &s;
  f.items = std::move(each);
  return f.count(n, n);
}
Field free(std::string key, std::string meaning) { return make(std::move(key), Type::kFree, "", std::move(meaning), ""); }

const Field* Section::find(std::string_view key) const {
  for (const auto& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

std::set<std::string> Section::keys(const std::string& variant) const {
  std::set<std::string> out;
  for (const auto& f : fields)
    if (f.only_for.empty() || std::find(f.only_for.begin(), f.only_for.end(), variant) != f.only_for.end())
      out.insert(f.key);
  return out;
}

Section top_level(const std::string& kind, std::string title, std::vector<Field> fields) {
  Section s{std::move(title), {}, "", {}};
  s.fields.push_back(choice("kind", {kind}, "the study that reads the file", "scenario format"));
  s.fields.push_back(integer("format_version", kScenarioFormatVersion, kScenarioFormatVersion,
                             "the version of the file's format", "scenario format"));
  s.fields.push_back(name("name", "names the run, its output files and figure labels"));
  s.fields.push_back(text("description", "free text shown in the report").optional("none"));
  for (auto& f : fields) s.fields.push_back(std::move(f));
  return s;
}

Reader::Reader(const YAML::Node& node, std::string path, const Section& s)
    : node_(node), path_(std::move(path)), section_(&s) {
  const std::string where = path_.empty() ? "file" : path_;
  if (!node_.IsMap()) throw InvalidParameter(fmt::format("{}: must be a map ({})", where, s.title));
  if (!s.discriminator.empty()) {
    const Field& d = declared(s.discriminator, {Type::kChoice});
    if (!node_[d.key]) throw InvalidParameter(fmt::format("{}: missing key (one of {})", at(d.key), fmt::join(d.choices, ", ")));
    variant_ = text(d.key);
  }
  const std::set<std::string> allowed = s.keys(variant_);
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const auto key = scalar_text(kv.first, at("<key>"), "a key");
    if (!allowed.count(key)) {
      const std::string near = nearest_key(key, allowed);
      const std::string variant = variant_.empty() ? "" : fmt::format(" for {} {}", s.discriminator, variant_);
      throw InvalidParameter(fmt::format("{}: unknown key{}{} (allowed: {})", at(key), variant,
                                         near.empty() ? "" : fmt::format(", did you mean `{}`?", near),
                                         fmt::join(allowed, ", ")));
    }
    if (!seen.insert(key).second) throw InvalidParameter(fmt::format("{}: duplicate key (each key at most once)", at(key)));
  }
  for (const auto& k : allowed)
    if (s.find(k)->required && !seen.count(k))
      throw InvalidParameter(fmt::format("{}: missing key ({})", at(k), s.find(k)->meaning));
}

std::string Reader::at(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

const Field& Reader::declared(std::string_view key, std::initializer_list<Type> types) const {
  const Field* f = section_->find(key);
  if (!f) throw std::logic_error(fmt::format("{}: read but not declared in its section ({})", at(key), section_->title));
  if (std::find(types.begin(), types.end(), f->type) == types.end())
    throw std::logic_error(fmt::format("{}: read as another type than declared", at(key)));
  read_.insert(f->key);
  return *f;
}

void Reader::done() const {
  for (const auto& k : section_->keys(variant_)) {
    if (read_.count(k) || k == section_->discriminator) continue;
    if (node_[k]) throw std::logic_error(fmt::format("{}: given in the file but never read", at(k)));
    if (!asked_.count(k)) throw std::logic_error(fmt::format("{}: declared but never read", at(k)));
  }
}

bool Reader::has(std::string_view key) const {
  if (!section_->find(key)) throw std::logic_error(fmt::format("{}: asked for but not declared", at(key)));
  asked_.insert(std::string(key));   // an absent optional key needs no more than the question
  return static_cast<bool>(node_[std::string(key)]);
}

void Reader::check_limits(const Field& f, const std::string& where, double v) const {
  const bool low_ok = !f.lo || (f.lo->strict ? v > f.lo->value : v >= f.lo->value);
  const bool high_ok = !f.hi || (f.hi->strict ? v < f.hi->value : v <= f.hi->value);
  if (!low_ok || !high_ok)
    throw InvalidParameter(fmt::format("{} = {}: must be {}{}; {}", where, with_unit(v, f.unit),
                                       f.unit.empty() || f.type == Type::kInteger ? f.limits_text()
                                                                                 : f.limits_text() + " " + f.unit,
                                       eq_suffix(f.equation), f.meaning));
}

double Reader::number_at(const YAML::Node& n, const Field& f, const std::string& where) const {
  const std::string t = scalar_text(n, where, "a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InvalidParameter(fmt::format("{}: '{}' is not a number ({}{})", where, t, f.meaning,
                                       f.unit.empty() ? "" : ", in " + f.unit));
  }
  core::require_finite(where, v, f.equation.empty() ? "scenario format" : f.equation);
  check_limits(f, where, v);
  return v;
}

double Reader::number(std::string_view key) const {
  const Field& f = declared(key, {Type::kNumber});
  if (!has(key)) {
    if (!f.default_value) throw std::logic_error(fmt::format("{}: optional without a declared default", at(key)));
    return *f.default_value;
  }
  return number_at(node_[f.key], f, at(key));
}

double Reader::number_or(std::string_view key, double fallback) const {
  const Field& f = declared(key, {Type::kNumber});
  return has(key) ? number_at(node_[f.key], f, at(key)) : fallback;
}

long long Reader::integer(std::string_view key) const {
  const Field& f = declared(key, {Type::kInteger});
  if (!has(key)) {
    if (!f.default_value) throw std::logic_error(fmt::format("{}: optional without a declared default", at(key)));
    return static_cast<long long>(*f.default_value);
  }
  const std::string where = at(key);
  const std::string t = scalar_text(node_[f.key], where, "an integer");
  long long v = 0;
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(t.data(), end, v);
  const auto lo = static_cast<long long>(f.lo->value), hi = static_cast<long long>(f.hi->value);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && ptr == end && (v < lo || v > hi)))
    throw InvalidParameter(fmt::format("{} = {}: must be an integer in [{}, {}]{}; {}", where, t, lo, hi,
                                       eq_suffix(f.equation), f.meaning));
  if (ec != std::errc() || ptr != end)
    throw InvalidParameter(fmt::format("{}: '{}' is not an integer ({}){}", where, t, f.meaning, eq_suffix(f.equation)));
  return v;
}

bool Reader::boolean(std::string_view key) const {
  const Field& f = declared(key, {Type::kBoolean});
  if (!has(key)) {
    if (!f.default_value) throw std::logic_error(fmt::format("{}: optional without a declared default", at(key)));
    return *f.default_value != 0;
  }
  const std::string t = scalar_text(node_[f.key], at(key), "true or false");
  if (t == "true") return true;
  if (t == "false") return false;
  throw InvalidParameter(fmt::format("{}: '{}' must be true or false ({})", at(key), t, f.meaning));
}

std::string Reader::text(std::string_view key) const {
  const Field& f = declared(key, {Type::kText, Type::kName, Type::kChoice});
  if (!has(key)) {
    if (f.type == Type::kChoice && !f.required && !f.default_doc.empty()) return f.default_doc;
    throw std::logic_error(fmt::format("{}: optional text read without a fallback", at(key)));
  }
  const std::string t = scalar_text(node_[f.key], at(key));
  if (f.type == Type::kName) return require_identifier(at(key), t);
  if (f.type == Type::kChoice && std::find(f.choices.begin(), f.choices.end(), t) == f.choices.end())
    throw InvalidParameter(fmt::format("{}: '{}' must be {} ({}){}", at(key), t, one_of(f.choices), f.meaning,
                                       eq_suffix(f.equation)));
  return t;
}

std::string Reader::text_or(std::string_view key, std::string fallback) const {
  declared(key, {Type::kText, Type::kName, Type::kChoice});
  return has(key) ? text(key) : fallback;
}

Range Reader::range(std::string_view key) const {
  const Field& f = declared(key, {Type::kRange});
  const YAML::Node n = node_[f.key];
  const std::string where = at(key);
  if (!n) throw std::logic_error(fmt::format("{}: optional range read without has()", where));
  if (!n.IsSequence() || n.size() != 2)
    throw InvalidParameter(fmt::format("{}: must be a [low, high] list ({})", where, f.meaning));
  const Range r{number_at(n[0], f, where + "[0]"), number_at(n[1], f, where + "[1]")};
  if (!(r[0] <= r[1]))
    throw InvalidParameter(fmt::format("{} = [{}, {}]: low must be <= high{}", where, r[0], r[1], eq_suffix(f.equation)));
  return r;
}

std::vector<double> Reader::numbers(std::string_view key) const {
  const Field& f = declared(key, {Type::kNumbers});
  const YAML::Node n = node_[f.key];
  const std::string where = at(key);
  if (!n) throw std::logic_error(fmt::format("{}: optional list read without has()", where));
  const std::string size = f.min_items == f.max_items ? fmt::format("{}", f.min_items)
                                                      : fmt::format("{} to {}", f.min_items, f.max_items);
  if (!n.IsSequence() || n.size() < f.min_items || n.size() > f.max_items)
    throw InvalidParameter(fmt::format("{}: must be a list of {} numbers{} ({})", where, size,
                                       f.items.empty() ? "" : " (" + f.items + ")", f.meaning));
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number_at(n[i], f, fmt::format("{}[{}]", where, i)));
  return v;
}

std::array<double, 2> Reader::pair(std::string_view key) const {
  const Field& f = declared(key, {Type::kNumbers});
  if (f.min_items != 2 || f.max_items != 2) throw std::logic_error(fmt::format("{}: read as a pair, not declared as one", at(key)));
  const auto v = numbers(key);
  return {v[0], v[1]};
}

std::array<double, 2> Reader::either(std::string_view key) const {
  const Field& f = declared(key, {Type::kEither});
  const YAML::Node n = node_[f.key];
  const std::string where = at(key);
  if (!n) throw std::logic_error(fmt::format("{}: optional value read without has()", where));
  if (n.IsScalar()) {
    const double v = number_at(n, f, where);
    return {v, v};
  }
  if (!n.IsSequence() || n.size() != 2)
    throw InvalidParameter(fmt::format("{}: must be a number (for both) or a list [{}] ({})", where,
                                       f.items.empty() ? "first, second" : f.items, f.meaning));
  return {number_at(n[0], f, where + "[0]"), number_at(n[1], f, where + "[1]")};
}

std::vector<std::vector<double>> Reader::matrix(std::string_view key) const {
  const Field& f = declared(key, {Type::kMatrix});
  const YAML::Node rows = node_[f.key];
  const std::string where = at(key);
  if (!rows) throw std::logic_error(fmt::format("{}: optional matrix read without has()", where));
  if (!rows.IsSequence() || rows.size() < f.min_items || rows.size() > f.max_items)
    throw InvalidParameter(fmt::format("{}: must be a list of 1 to {} rows, each a list of numbers ({})", where, f.max_items,
                                       f.meaning));
  std::vector<std::vector<double>> m;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row = fmt::format("{}[{}]", where, i);
    if (!rows[i].IsSequence() || rows[i].size() == 0 || rows[i].size() > f.max_items)
      throw InvalidParameter(fmt::format("{}: must be a list of 1 to {} numbers", row, f.max_items));
    if (i > 0 && rows[i].size() != m[0].size())
      throw InvalidParameter(fmt::format("{}: has {} entries, row 0 has {} (a matrix's rows have one length)", row,
                                         rows[i].size(), m[0].size()));
    m.emplace_back();
    for (std::size_t j = 0; j < rows[i].size(); ++j) m.back().push_back(number_at(rows[i][j], f, fmt::format("{}[{}]", row, j)));
  }
  return m;
}

std::vector<std::string> Reader::choice_list(std::string_view key) const {
  const Field& f = declared(key, {Type::kChoiceList});
  const YAML::Node n = node_[f.key];
  const std::string where = at(key);
  if (!n) throw std::logic_error(fmt::format("{}: optional list read without has()", where));
  if (!n.IsSequence() || n.size() < f.min_items || n.size() > f.max_items)
    throw InvalidParameter(fmt::format("{}: must be a list of {} to {} of {} ({})", where, f.min_items, f.max_items,
                                       fmt::join(f.choices, ", "), f.meaning));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = fmt::format("{}[{}]", where, i);
    const std::string t = scalar_text(n[i], item);
    if (std::find(f.choices.begin(), f.choices.end(), t) == f.choices.end())
      throw InvalidParameter(fmt::format("{}: '{}' must be {}{}", item, t, one_of(f.choices), eq_suffix(f.equation)));
    if (std::find(out.begin(), out.end(), t) != out.end())
      throw InvalidParameter(fmt::format("{}: '{}' is listed twice (each at most once)", item, t));
    out.push_back(t);
  }
  return out;
}

Reader Reader::child(std::string_view key) const {
  const Field& f = declared(key, {Type::kSection});
  if (!has(key)) throw std::logic_error(fmt::format("{}: optional section read without has()", at(key)));
  return Reader(node_[f.key], at(key), *f.section);
}

std::vector<Reader> Reader::items(std::string_view key) const {
  const Field& f = declared(key, {Type::kSectionList, Type::kSectionOrList});
  const YAML::Node n = node_[f.key];
  const std::string where = at(key);
  if (!n) throw std::logic_error(fmt::format("{}: optional list read without has()", where));
  if (f.type == Type::kSectionOrList) {
    if (n.IsMap()) return {Reader(n, where, *f.section)};
    if (!n.IsSequence() || n.size() != f.max_items)
      throw InvalidParameter(fmt::format("{}: must be one map (for all) or a list of {} maps (one per {})", where, f.max_items,
                                         f.items));
  }
  if (!n.IsSequence() || n.size() < f.min_items || n.size() > f.max_items)
    throw InvalidParameter(fmt::format("{}: must be a list of {} to {} entries ({})", where, f.min_items, f.max_items, f.meaning));
  std::vector<Reader> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.emplace_back(n[i], fmt::format("{}[{}]", where, i), *f.section);
  return out;
}

nlohmann::json Reader::free(std::string_view key) const {
  const Field& f = declared(key, {Type::kFree});
  return has(key) ? yaml_to_json(node_[f.key], at(key)) : nlohmann::json();
}

Reader open_scenario(const YAML::Node& root, const std::string& file, const std::string& kind, const Section& top) {
  require_kind(root, file, kind);
  Reader r(root, "", top);
  r.text("kind");
  r.integer("format_version");
  return r;
}

void Reader::fail(std::string_view key, double value, const std::string& rule, const std::string& equation) const {
  const Field* f = section_->find(key);
  const std::string unit = f ? f->unit : "";
  const std::string eq = !equation.empty() ? equation : f ? f->equation : "";
  throw InvalidParameter(fmt::format("{} = {}: must {}{}", at(key), with_unit(value, unit), rule, eq_suffix(eq)));
}

void Reader::fail(std::string_view key, const std::string& message) const {
  throw InvalidParameter(fmt::format("{}: {}", at(key), message));
}

}  // namespace smcv::analysis::schema
