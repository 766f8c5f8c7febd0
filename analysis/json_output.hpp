#pragma once
// JSON forms of bounds and runs: the keys CI consumers rely on (issue 2), SI units.
#include <nlohmann/json.hpp>

#include "analysis/robot_bounds.hpp"
#include "analysis/robot_simulation.hpp"
#include "analysis/safety_simulation.hpp"
#include "analysis/scenario.hpp"

namespace smcv::analysis {

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs);
nlohmann::json certified_json(const core::Certified& c);
// `bounds` output: hypotheses, segments (with the thesis's values), psi_bound.
nlohmann::json bounds_json(const Scenario& s, const ScenarioBounds& b);
// `simulate` output: segments, worst_constraint_margin_rad_s, verdicts.
nlohmann::json run_json(const RunResult& r);
nlohmann::json verdicts_json(const std::vector<core::Verdict>& verdicts);
nlohmann::json psi_json(const Scenario& s, const proofs_check::PsiBracket& psi);
// Safety scenarios (issue 3): `bounds` output with the `safety` object, and one run.
nlohmann::json safety_bounds_json(const Scenario& s, const SafetyScenarioBounds& b);
nlohmann::json safety_run_json(const SafetyRunResult& r);

}  // namespace smcv::analysis
