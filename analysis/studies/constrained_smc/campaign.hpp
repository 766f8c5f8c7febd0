#pragma once
// Monte-Carlo campaigns of a robot scenario over payload, friction and initial configuration
// (analysis/common/campaign_runner.hpp runs them).
#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"

namespace smcv::analysis {

// The random draw of run `index` (payload, friction, initial state inside the campaign box).
RunSetup draw_run(const Scenario& campaign, unsigned long long seed, int index);

// The summary JSON of DESIGN.md: runs, passed, bound_violations,
// assumption_violations, worst (per property), seed.
nlohmann::json run_campaign(const Scenario& s, const CampaignOptions& options);

// The same on a campaign view (campaign_view(s)) whose bounds are already computed and hold.
nlohmann::json run_campaign(const Scenario& campaign, const ScenarioBounds& bounds,
                            const CampaignOptions& options);

}  // namespace smcv::analysis
