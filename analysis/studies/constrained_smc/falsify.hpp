#pragma once
// Falsification (issue 15, item 2): a global optimizer (NLopt) searches the campaign box for the run
// that comes closest to breaking a claim, beside a Monte-Carlo campaign of as many runs.
//
// The run's robustness is the smallest, over its verdicts, of margin / the smallest value of the
// bound it checks (json_helpers' robustness(): < 0 the bound was exceeded at that sample, 1 the value
// stayed at zero). A run whose assumptions fail verifies nothing and is never a counterexample: its
// robustness is +infinity for the search.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/robot_simulation.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"

namespace smcv::analysis {

// The campaign box as the unit cube: payload, fv, fs, q0 offset per joint, q'0 per joint.
inline constexpr int kBoxDimensions = 7;
using BoxPoint = std::array<double, kBoxDimensions>;
RunSetup setup_at(const Scenario& campaign, const BoxPoint& u);

struct Robustness {
  double value = 0;        // +inf: assumptions failed (or no verdict applied)
  std::string property;    // the verdict that set it
  bool violated = false;   // a verdict's outcome is "violated"
};
Robustness run_robustness(const RunResult& r);

// The NLopt algorithms offered: isres, crs2, direct_l, esch.
std::vector<std::string> falsify_algorithms();

struct FalsifyOptions {
  int budget = 100;                 // simulations per search, >= 1
  unsigned long long seed = 0;      // the optimizer's and the Monte-Carlo campaign's seed
  std::string algorithm = "esch";
  bool progress = false;
};

struct SearchResult {
  Robustness worst;                 // the least robust run found
  BoxPoint at{};                    // where (unit cube)
  int simulations = 0;              // run (a search stops at its first violation)
  int first_violation = -1;         // 1-based simulation that first violated a bound; -1: none
};

struct Falsification {
  SearchResult search, monte_carlo;
  std::string algorithm;
};

// Searches the campaign box of `simulated` (the scenario the bounds are claimed for, or a broken
// variant of it) against `bounds`, the claimed scenario's compute_bounds(campaign_view(...)).
// Throws core::InvalidParameter on a budget < 1, an unknown algorithm or a failed hypothesis.
Falsification falsify(const ScenarioBounds& bounds, const Scenario& simulated, const FalsifyOptions& o);

nlohmann::json falsification_json(const Scenario& campaign, const Falsification& f);

}  // namespace smcv::analysis
