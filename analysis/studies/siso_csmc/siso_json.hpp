#pragma once
// JSON of a SISO scenario's bounds, runs and reachability result.
#include <nlohmann/json.hpp>

#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/siso_loop.hpp"

namespace smcv::analysis {

nlohmann::json siso_parameters(const SisoScenario& s);
nlohmann::json siso_bounds_json(const SisoScenario& s, const SisoChecks& c);
nlohmann::json siso_run_json(const SisoRun& r);
nlohmann::json reach_json(const SisoScenario& s, const ReachResult& r);

}  // namespace smcv::analysis
