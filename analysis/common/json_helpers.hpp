#pragma once
// JSON forms of the records every study reports: hypotheses, certified values, verdicts.
#include <vector>

#include <nlohmann/json.hpp>

#include "core/records.hpp"

namespace smcv::analysis {

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs);
nlohmann::json certified_json(const core::Certified& c);
nlohmann::json verdicts_json(const std::vector<core::Verdict>& verdicts);

}  // namespace smcv::analysis
