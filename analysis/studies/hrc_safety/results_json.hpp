#pragma once
// JSON forms of a safety scenario: `bounds` output with the `safety` object, and one run.
#include <nlohmann/json.hpp>

#include "analysis/studies/hrc_safety/scenario.hpp"
#include "analysis/studies/hrc_safety/simulation.hpp"

namespace smcv::analysis {

// robot_parameters() with the contour graph, the stop zone and the obstacle in place of (5.151).
nlohmann::json safety_parameters(const SafetyScenario& s);
nlohmann::json safety_bounds_json(const SafetyScenario& s, const SafetyScenarioBounds& b);
nlohmann::json safety_run_json(const SafetyRunResult& r);

}  // namespace smcv::analysis
