#pragma once
// The thesis's printed values are references for the thesis's parameters only. A scenario's
// `thesis:` block names the parameters it belongs to by their hash, `parameters_fnv1a: "<16 hex>"`
// (`smcverify bounds --json` and the report print a scenario's hash); a report compares with the
// thesis only when the scenario's parameters have that hash, and otherwise says "different
// parameters" (a user's copy of a thesis scenario with other gains compares with nothing).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

struct ThesisReference {
  nlohmann::json block;      // the scenario's thesis block (null: none)
  std::string hash;          // fnv1a64 of the parameters' JSON
  std::string stated_hash;   // the block's parameters_fnv1a ("" if it has none)
  bool applies = false;
  // The block if it applies; the text "different parameters" (or "parameters not stated" for a
  // block without parameters_fnv1a) if it does not; null if there is none.
  nlohmann::json effective() const;
  // For the report: {"parameters_fnv1a", "thesis_parameters_fnv1a", "applies", "status", "note"}; status
  // is "compared" or the text of effective().
  nlohmann::json summary() const;
};

// One result row of a table whose rows depend on different parameters (a comparison of controllers):
// the row's entry in the thesis block carries its own parameters_fnv1a, the hash of what that row
// depends on, and is compared only when that is the hash of `parameters` (the row's own), so a copy
// that keeps some rows' parameters still compares those rows.
struct ThesisRow {
  nlohmann::json values;     // the entry without its hash (null: the block has no such row)
  std::string hash;          // fnv1a64 of the row's parameters
  std::string stated_hash;   // the entry's parameters_fnv1a ("" if none)
  bool applies = false;
  // values if it applies; "different parameters" or "parameters not stated" if not; null without an entry.
  nlohmann::json effective() const;
};
ThesisRow thesis_row(const nlohmann::json& entry, const nlohmann::json& parameters);
// For the report, like ThesisReference::summary(): {"rows", "compared", "status", "note"}.
nlohmann::json rows_summary(const std::vector<ThesisRow>& rows);

// A compared row as text: "  thesis: e^2 0.0032099 m^2 (suite -0.12 %), ..." (the row's values and
// their `<key>_difference_percent`); "  thesis: different parameters" for a row that is not compared;
// "" without thesis values.
struct ThesisColumn {
  const char* key;
  const char* label;
  const char* unit;
};
std::string thesis_text(const nlohmann::json& row, std::initializer_list<ThesisColumn> columns);

// Every parameters_fnv1a in a thesis block (its top level or a row's) is 16 lower-case hex digits;
// otherwise throws core::InvalidParameter naming its path.
void check_thesis_block(const nlohmann::json& block, const std::string& path);

// `parameters`: what the thesis values depend on, in SI with unit-suffixed keys.
ThesisReference thesis_reference(const nlohmann::json& block, const nlohmann::json& parameters);

}  // namespace smcv::analysis
