#pragma once
// JSON of a SISO scenario's bounds, runs and reachability result.
#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/simulation.hpp"

namespace smcv::analysis {

nlohmann::json siso_parameters(const SisoScenario& s);
nlohmann::json siso_bounds_json(const SisoScenario& s, const SisoChecks& c);
nlohmann::json siso_run_json(const SisoRun& r);
nlohmann::json reach_json(const SisoScenario& s, const ReachResult& r);
// The claim a reachability run states, (5.31)-(5.32) at every step for every admissible Psi_k, Gamma_k:
// holds when proved, exceeded when a sampled counterexample breaks it, else not checked (the enclosure
// was too coarse to decide: the failure and what to change).
SectionClaim reach_claim(const ReachResult& r);

}  // namespace smcv::analysis
