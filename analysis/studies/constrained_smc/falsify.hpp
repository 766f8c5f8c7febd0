#pragma once
// Falsification of a robot scenario: the search of analysis/common/robustness_search
// over the campaign box, beside a Monte-Carlo campaign of as many runs (the campaign's own draws).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/robustness_search.hpp"

#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"

namespace smcv::analysis {

// The campaign box as the unit cube: payload, fv, fs, q0 offset per joint, q'0 per joint.
inline constexpr int kBoxDimensions = 7;
RunSetup setup_at(const Scenario& campaign, const std::vector<double>& u);

// Besides the box the search chooses a disturbance inside the theorems' assumptions: an additive joint
// acceleration d_j (a torque M(q) d), kDisturbanceLevels piecewise-constant levels per joint in
// [-h_j, h_j] with h_j = Psi_M_j - the certified sup |Psi_j| (the Psi bracket's upper end, (5.156)), so
// sup |Psi_j + d_j| <= Psi_M_j wherever the bracket holds (the run still monitors |Psi_j| itself). Level k
// holds on [k T, (k + 1) T) / kDisturbanceLevels, T the sum over the moves of min(max_segment_s,
// tf_max + hold_s). The random runs are the campaign's own draws, without disturbance.
inline constexpr int kDisturbanceLevels = 4;
inline constexpr int kSearchDimensions = kBoxDimensions + 2 * kDisturbanceLevels;
core::Vec2 disturbance_headroom(const Scenario& campaign, const ScenarioBounds& bounds);
RunSetup search_setup_at(const Scenario& campaign, const ScenarioBounds& bounds, const std::vector<double>& u);

Robustness run_robustness(const RunResult& r);


struct Falsification {
  SearchResult search, monte_carlo;
  std::string algorithm;
};

// Searches the campaign box of `simulated` (the scenario the bounds are claimed for, or a broken
// variant of it) against `bounds`, the claimed scenario's compute_bounds(campaign_view(...)).
// Throws core::InvalidParameter on a budget < 1, an unknown algorithm or a failed hypothesis.
Falsification falsify(const ScenarioBounds& bounds, const Scenario& simulated, const SearchOptions& o);

nlohmann::json falsification_json(const Scenario& campaign, const ScenarioBounds& bounds, const Falsification& f);

}  // namespace smcv::analysis
