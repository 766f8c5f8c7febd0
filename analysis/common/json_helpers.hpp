#pragma once
// JSON forms of the records every study reports: hypotheses, certified values, verdicts.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/records.hpp"

namespace smcv::analysis {

// FNV-1a, 64 bits, as 16 hex digits: an integrity check against mixing up campaigns or parameter
// sets, not a defence against forgery.
std::string fnv1a64(const std::string& bytes);

// Whether `j` is the string `s` (false for any other type), without building a JSON value of `s` as
// comparing with == does.
bool string_is(const nlohmann::json& j, std::string_view s);

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs);
nlohmann::json certified_json(const core::Certified& c);
// A verdict's worst value / bound, null when no bound was positive (NaN).
nlohmann::json ratio_json(double ratio);

nlohmann::json verdicts_json(const std::vector<core::Verdict>& verdicts);

// The robustness of one verdict: its margin divided by the smallest value of the bound it checks
// (`tolerance_bound`), so 0 is the bound, -1 twice the bound, 1 a value of 0. The run's robustness is
// the smallest over its applicable verdicts: {"value", "property"}, or null if none applies (a run
// whose assumptions fail has none: it verifies nothing).
double robustness(const nlohmann::json& verdict);
nlohmann::json worst_robustness(const nlohmann::json& verdicts, bool assumptions_hold);

}  // namespace smcv::analysis
