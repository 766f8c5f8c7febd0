#pragma once
// The Monte-Carlo campaign of a SISO scenario: run k starts uniformly in the initial box under a drawn
// piecewise-constant disturbance (draw_siso_run), checked against the claimed scenario's bounds.
#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/studies/siso_csmc/siso_loop.hpp"

namespace smcv::analysis {

nlohmann::json run_siso_campaign(const SisoScenario& s, const SisoChecks& c, const CampaignOptions& o);

}  // namespace smcv::analysis
