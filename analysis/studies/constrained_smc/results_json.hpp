#pragma once
// JSON forms of a robot scenario's bounds and runs: the keys CI consumers rely on, SI units.
#include <nlohmann/json.hpp>

#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"

namespace smcv::analysis {

// `bounds` output: hypotheses, segments (with the thesis's values), psi_bound.
nlohmann::json bounds_json(const Scenario& s, const ScenarioBounds& b);
// `simulate` output: segments, worst_constraint_margin_rad_s, verdicts.
nlohmann::json run_json(const RunResult& r);
nlohmann::json psi_json(const Scenario& s, const proofs_check::PsiBracket& psi);
nlohmann::json waypoints_json(const Scenario& s);

// The parameters a report section states, SI with unit-suffixed keys: "bounds" (what Theorem 14's
// values depend on: controller, constraints, waypoints, initial box; the thesis reference is tied to
// their hash) and "run" (robot, payload, simulation, campaign).
nlohmann::json robot_parameters(const Scenario& s);

}  // namespace smcv::analysis
