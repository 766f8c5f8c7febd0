#pragma once
// Safety campaigns: run k draws payload and friction as a robot campaign does, and an obstacle plan
// whose kind cycles through safety.campaign_paths. The summary adds collisions (runs with a contact),
// collisions_above_bound, worst_collision_speed_m_s and a per-obstacle-kind table.
#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/studies/hrc_safety/scenario.hpp"
#include "analysis/studies/hrc_safety/simulation.hpp"

namespace smcv::analysis {

SafetyRunSetup draw_safety_run(const SafetyScenario& campaign, unsigned long long seed, int index);
nlohmann::json run_safety_campaign(const SafetyScenario& campaign, const SafetyScenarioBounds& bounds,
                                   const CampaignOptions& options);

}  // namespace smcv::analysis
