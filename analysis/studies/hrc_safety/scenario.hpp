#pragma once
// Safety scenarios of Section 5.2 (`kind: hrc_safety`, format in scenarios/README.md): the robot
// task of a constrained_smc scenario with the `safety:` block, which replaces the quadratic bound
// (5.151) by the contour graph (5.198) and adds the stop zone, the obstacle and its paths.
#include <string>
#include <vector>

#include "analysis/studies/constrained_smc/scenario.hpp"
#include "controllers/safety/contour_graph.hpp"

namespace smcv::analysis {

// One leg of a scripted obstacle path: straight to `to` at `speed`, then `dwell_s` at rest.
struct ObstacleLeg {
  core::Vec2 to;
  double speed = 0;     // [m/s], <= v_oc,M (5.196)
  double dwell_s = 0;
};

// The safety concept of Section 5.2 (the `safety:` block): it replaces the quadratic bound
// (5.151) by the contour graph (5.198).
struct SafetySpec {
  controllers::ContourLimits contour;   // (5.198); the disk radius is safety_graph()'s
  double b = 0;                      // stop-zone size [m]
  double ro = 0;                     // obstacle radius [m], (5.194)
  double v_max = 0;                  // v_oc,M [m/s], (5.196)
  core::Vec2 obstacle_start = core::Vec2::Zero();
  std::vector<ObstacleLeg> path;     // the scripted path of the nominal run
  std::vector<std::string> campaign_paths;   // kinds drawn by campaigns
  double max_time_s = 60;            // a run ends at the latest here
  double negative_control_b = 0;     // the report's undersized stop zone [m] (0: none)
};

// The robot task (its `bound` unused: the contour graph replaces (5.151)) and the safety concept.
struct SafetyScenario {
  Scenario task;
  SafetySpec safety;
};

// The contour graph of the scenario: its limits with the disk radius d1 + d2 + b (5.197).
controllers::ContourGraph safety_graph(const SafetyScenario& s);

// A `kind: hrc_safety` file.
const schema::Section& hrc_safety_schema();
SafetyScenario load_safety_scenario(const std::string& path);

// The scenario with another stop-zone size b (the safety disk follows, (5.197)).
SafetyScenario with_stop_zone_size(SafetyScenario s, double b);

// The most sampling steps one run can take: it ends at safety.max_time_s.
double safety_steps_per_run(const SafetyScenario& s);

// The scenario as a campaign sees it: initial box widened by the perturbation.
SafetyScenario campaign_view(const SafetyScenario& s);

}  // namespace smcv::analysis
