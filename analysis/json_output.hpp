#pragma once
// JSON forms of bounds and runs: the keys CI consumers rely on (issue 2), SI units.
#include <nlohmann/json.hpp>

#include "analysis/robot_bounds.hpp"
#include "analysis/robot_simulation.hpp"
#include "analysis/scenario.hpp"

namespace smcv::analysis {

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs);
nlohmann::json certified_json(const core::Certified& c);
// `bounds` output: hypotheses, segments (with the thesis's values), psi_bound.
nlohmann::json bounds_json(const Scenario& s, const ScenarioBounds& b);
// `simulate` output: segments, worst_constraint_margin_rad_s, verdicts.
nlohmann::json run_json(const RunResult& r);

}  // namespace smcv::analysis
