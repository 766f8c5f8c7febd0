#pragma once
// The batched engine of a safety campaign (Section 5.2): runs advanced together in SIMD lanes
// as the robot's (constrained_smc/batched_simulation.hpp), each lane with its own obstacle (its plan's
// legs, pursuit of the nearest robot point), stop zone (5.199), Algorithm 4's set-point shifting,
// contour graph (5.198), (5.217)-(5.218), contacts and waypoint task, all with masks. It gives
// simulate_safety()'s SafetyRunResult (without trace) through the same safety_initial_violation() and
// finish_safety_run().
#include <span>
#include <string>
#include <vector>

#include "analysis/studies/hrc_safety/simulation.hpp"

namespace smcv::analysis {

// simulate_safety(s, bounds, setup) of every setup, without trace, with the kernel `isa` names (empty:
// the best). Throws core::InvalidParameter if !batch_supports(s) (batched_simulation.hpp) or `isa` is not one this
// machine runs. A run's result depends on its setup alone.
std::vector<SafetyRunResult> simulate_safety_batch(const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                                                   std::span<const SafetyRunSetup> setups, const std::string& isa = "");

}  // namespace smcv::analysis
