#pragma once
// Monte-Carlo campaigns over payload, friction and initial configuration. Run k draws from
// core::make_rng(seed, k), so results do not depend on threads or shards. Each finished run is
// appended as one JSON line to DIR/runs.jsonl; --resume skips the runs already there.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/robot_bounds.hpp"
#include "analysis/robot_simulation.hpp"
#include "analysis/safety_simulation.hpp"
#include "analysis/scenario.hpp"

namespace smcv::analysis {

struct CampaignOptions {
  int runs = 32;
  int threads = 1;
  unsigned long long seed = 1;
  int shard_index = 0;         // K - 1 of --shard K/N
  int shard_count = 1;
  std::string out_dir;         // empty: keep results in memory only
  bool resume = false;
  bool progress = true;        // runs done, rate, ETA on stderr
};

// The random draw of run `index` (payload, friction, initial state inside the campaign box).
RunSetup draw_run(const Scenario& campaign, unsigned long long seed, int index);

// The summary JSON of DESIGN.md / issue 2: runs, passed, bound_violations,
// assumption_violations, worst (per property), seed.
nlohmann::json run_campaign(const Scenario& s, const CampaignOptions& options);

// The same on a campaign view (campaign_view(s)) whose bounds are already computed and hold.
nlohmann::json run_campaign(const Scenario& campaign, const ScenarioBounds& bounds,
                            const CampaignOptions& options);

// Safety scenarios: run k draws payload and friction as above, and an obstacle plan whose kind
// cycles through safety.campaign_paths. The summary adds collisions (runs with a contact),
// collisions_above_bound, worst_collision_speed_m_s and a per-obstacle-kind table.
SafetyRunSetup draw_safety_run(const Scenario& campaign, unsigned long long seed, int index);
nlohmann::json run_safety_campaign(const Scenario& campaign, const SafetyScenarioBounds& bounds,
                                   const CampaignOptions& options);

}  // namespace smcv::analysis
