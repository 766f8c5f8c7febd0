#pragma once
// The Monte-Carlo campaign of a SISO scenario: run k starts uniformly in the initial box under a drawn
// piecewise-constant disturbance (draw_siso_run), checked against the claimed scenario's bounds.
#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include <string>

#include "analysis/studies/siso_csmc/simulation.hpp"

namespace smcv::analysis {

// Empty when the simulated horizon reaches tf (5.121); else why the claims after tf go unchecked, and the fix.
std::string short_horizon(const SisoScenario& s, const SisoChecks& c);

// The campaign's summary; a claim no run reached names short_horizon's cause and fix.
nlohmann::json run_siso_campaign(const SisoScenario& s, const SisoChecks& c, const CampaignOptions& o);

}  // namespace smcv::analysis
