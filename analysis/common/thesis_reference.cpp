#include "analysis/common/thesis_reference.hpp"

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

void check_thesis_block(const nlohmann::json& block, const std::string& path) {
  if (!block.is_object()) return;
  for (const auto& [key, value] : block.items()) {
    if (value.is_object() && key != "parameters_fnv1a") check_thesis_block(value, path + "." + key);
    if (key != "parameters_fnv1a") continue;
    const bool hex = value.is_string() && value.get<std::string>().size() == 16 &&
                     value.get<std::string>().find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!hex)
      throw core::InvalidParameter(fmt::format("{}.parameters_fnv1a = {}: must be 16 lower-case hex digits, the hash "
                                               "of the parameters the thesis values belong to (--json: "
                                               "parameters_fnv1a)", path, value.dump()));
  }
}

ThesisRow thesis_row(const nlohmann::json& entry, const nlohmann::json& parameters) {
  ThesisRow r;
  r.hash = fnv1a64(parameters.dump());
  if (!entry.is_object()) return r;
  r.values = entry;
  if (entry.contains("parameters_fnv1a") && entry["parameters_fnv1a"].is_string())
    r.stated_hash = entry["parameters_fnv1a"].get<std::string>();
  r.values.erase("parameters_fnv1a");
  r.applies = !r.stated_hash.empty() && r.stated_hash == r.hash;
  return r;
}

nlohmann::json ThesisRow::effective() const {
  if (values.is_null()) return nullptr;
  if (applies) return values;
  return nlohmann::json(stated_hash.empty() ? "parameters not stated" : "different parameters");
}

std::string thesis_text(const nlohmann::json& row, std::initializer_list<ThesisColumn> columns) {
  if (row.is_null()) return "";
  if (row.is_string()) return "  thesis: " + row.get<std::string>();
  std::string out;
  for (const auto& c : columns) {
    if (!row.contains(c.key) || !row[c.key].is_number()) continue;
    const std::string diff = std::string(c.key) + "_difference_percent";
    out += fmt::format("{} {} {}{}", out.empty() ? "  thesis:" : ",", c.label, row[c.key].get<double>(),
                       std::string(c.unit).empty() ? "" : std::string(" ") + c.unit);
    if (row.contains(diff) && row[diff].is_number()) out += fmt::format(" (suite {:+.2f} %)", row[diff].get<double>());
  }
  return out;
}

nlohmann::json rows_summary(const std::vector<ThesisRow>& rows) {
  int with = 0, compared = 0;
  for (const auto& r : rows) with += !r.values.is_null(), compared += r.applies;
  const std::string status =
      with == 0 ? "no thesis values" : fmt::format("{} of {} rows with thesis values compared", compared, with);
  const std::string note =
      with == 0 ? "no thesis values for this scenario"
                : fmt::format("{} of the {} rows have thesis values; each is compared only when the parameters that row "
                              "depends on hash to the row's parameters_fnv1a; {} are", with, rows.size(), compared);
  return {{"rows", rows.size()}, {"with_thesis_values", with}, {"compared", compared}, {"status", status}, {"note", note}};
}

ThesisReference thesis_reference(const nlohmann::json& block, const nlohmann::json& parameters) {
  ThesisReference r;
  r.block = block;
  r.hash = fnv1a64(parameters.dump());
  if (block.is_object() && block.contains("parameters_fnv1a") && block["parameters_fnv1a"].is_string())
    r.stated_hash = block["parameters_fnv1a"].get<std::string>();
  r.applies = !r.stated_hash.empty() && r.stated_hash == r.hash;
  return r;
}

nlohmann::json ThesisReference::effective() const {
  if (block.is_null()) return nullptr;
  if (applies) return block;
  return nlohmann::json(stated_hash.empty() ? "parameters not stated" : "different parameters");
}

nlohmann::json ThesisReference::summary() const {
  std::string note;
  if (block.is_null())
    note = "no thesis values for this scenario";
  else if (applies)
    note = "the thesis values belong to these parameters (hash " + hash + ")";
  else if (stated_hash.empty())
    note = "the thesis block names no parameters_fnv1a: its values are not compared (these parameters: " + hash + ")";
  else
    note = "different parameters: the thesis values belong to parameters " + stated_hash + ", these are " + hash +
           "; nothing is compared with the thesis";
  const nlohmann::json text = effective();
  return {{"parameters_fnv1a", hash},
          {"thesis_parameters_fnv1a", stated_hash},
          {"applies", applies},
          {"status", text.is_string() ? text.get<std::string>() : std::string(applies ? "compared" : "no thesis values")},
          {"note", note}};
}

}  // namespace smcv::analysis
