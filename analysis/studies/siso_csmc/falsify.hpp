#pragma once
// Falsification of a SISO scenario: the search of analysis/common/robustness_search
// over the initial box and a piecewise-constant disturbance inside (5.34), beside as many campaign runs.
//
// Parameterization (the unit cube of 2 + 2 segments dimensions): the start (er, y') in the initial box;
// then per segment of ceil(steps / segments) steps a level Psi in [-Psi_M, Psi_M] and a level Gamma in
// [Gamma_m, Gamma_M] of the scenario's plant, so every searched disturbance satisfies the assumptions.
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/robustness_search.hpp"
#include "analysis/studies/siso_csmc/simulation.hpp"

namespace smcv::analysis {

struct SisoSetup {
  SisoStart start;
  SisoDisturbance disturbance;
};
int siso_dimensions(const SisoScenario& s);
SisoSetup siso_setup_at(const SisoScenario& s, const std::vector<double>& u);

// Campaign run `index`: the start uniform in the initial box, draw_disturbance, from make_rng(seed, index).
SisoSetup draw_siso_run(const SisoScenario& s, unsigned long long seed, int index);

Robustness siso_robustness(const SisoRun& r);

struct SisoFalsification {
  SearchResult search, monte_carlo;
  std::string algorithm;
};

// Searches `simulated` (the claimed scenario or a variant of its controller) against `checks` (of the
// claimed scenario). Throws core::InvalidParameter on a budget < 1 or an unknown algorithm.
SisoFalsification falsify_siso(const SisoChecks& checks, const SisoScenario& simulated, const SearchOptions& o);

nlohmann::json siso_falsification_json(const SisoScenario& s, const SisoFalsification& f);

}  // namespace smcv::analysis
