#pragma once
// The thesis's printed values are references for the thesis's parameters only. A scenario's
// `thesis:` block names the parameters it belongs to by their hash, `parameters_fnv1a: "<16 hex>"`
// (`smcverify bounds --json` and the report print a scenario's hash); a report compares with the
// thesis only when the scenario's parameters have that hash, and otherwise says "different
// parameters" (a user's copy of a thesis scenario with other gains compares with nothing).
#include <string>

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

// A thesis block's parameters_fnv1a, if present, is 16 lower-case hex digits; otherwise throws
// core::InvalidParameter naming `path`.parameters_fnv1a.
void check_thesis_block(const nlohmann::json& block, const std::string& path);

// `parameters`: what the thesis values depend on, in SI with unit-suffixed keys.
ThesisReference thesis_reference(const nlohmann::json& block, const nlohmann::json& parameters);

}  // namespace smcv::analysis
