#pragma once
// Robot scenarios (scenarios/*.yaml, format in scenarios/README.md): waypoints, payload,
// constraint bound (5.151), controller parameters (Table 5.3), initial set, simulation and
// campaign settings, and the thesis's values for comparison. Unknown or missing keys, NaN,
// non-positive widths and unreachable waypoints throw core::InvalidParameter.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/constraint_bounds.hpp"
#include "controllers/contour_graph.hpp"
#include "controllers/csmc_params.hpp"
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::analysis {

struct Waypoint {
  std::string name;
  core::Vec2 xy;   // [m]
  core::Vec2 q;    // joint angles by inverse kinematics [rad]
};

using Range = std::array<double, 2>;

// One leg of a scripted obstacle path: straight to `to` at `speed`, then `dwell_s` at rest.
struct ObstacleLeg {
  core::Vec2 to;
  double speed = 0;     // [m/s], <= v_oc,M (5.196)
  double dwell_s = 0;
};

// The safety concept of Section 5.2 (the `safety:` block): it replaces the quadratic bound
// (5.151) by the contour graph (5.198).
struct SafetySpec {
  controllers::ContourGraph graph;   // disk_radius = d1 + d2 + b (5.197)
  double b = 0;                      // stop-zone size [m]
  double ro = 0;                     // obstacle radius [m], (5.194)
  double v_max = 0;                  // v_oc,M [m/s], (5.196)
  core::Vec2 obstacle_start = core::Vec2::Zero();
  std::vector<ObstacleLeg> path;     // the scripted path of the nominal run
  std::vector<std::string> campaign_paths;   // kinds drawn by campaigns
  double max_time_s = 60;            // a run ends at the latest here
  double negative_control_b = 0;     // the report's undersized stop zone [m] (0: none)
};

struct Scenario {
  std::string name;
  std::string description;
  plants::TwoLinkParams robot;                  // the true plant (Table 5.1 + overrides)
  std::vector<Waypoint> waypoints;              // visited in order
  double payload_kg = 0;                        // mass picked up at `pick_at`
  std::string pick_at;                          // waypoint name, empty: no payload
  controllers::QuadraticBound bound;            // (5.151)
  std::array<controllers::CsmcParams, 2> joints;
  std::array<double, 2> mu_e_fraction{0.01, 0.01};   // mu_e = fraction eta_m sqrt2 (Prop. 16)
  core::Vec2 q_halfwidth = core::Vec2::Zero();       // initial box around the first waypoint [rad]
  core::Vec2 qdot_halfwidth = core::Vec2::Zero();    // |q'(t0)| <= [rad/s]
  double dt = 1e-4;                             // sampling time [s]
  bool rk4 = false;                             // integrator: Euler (thesis) or RK4
  double hold_s = 0.5;                          // time kept after reaching before moving on
  bool run_to_tf = true;                        // extend every segment to its guaranteed tf
  double max_segment_s = 120;
  // Monte-Carlo ranges
  Range payload_range{0, 0}, fv_range{0.2, 0.2}, fs_range{0.4, 0.4};
  double q0_perturb = 0;                        // [rad], added to the initial box
  unsigned long long seed = 1;
  nlohmann::json thesis;                        // the thesis's values, for the report only
  std::optional<SafetySpec> safety;             // Section 5.2 scenarios
};

Scenario load_scenario(const std::string& path);

// A safety scenario with another stop-zone size b (the safety disk follows, (5.197)).
Scenario with_stop_zone_size(Scenario s, double b);

// The scenario as a campaign sees it: initial box widened by the perturbation.
Scenario campaign_view(const Scenario& s);

}  // namespace smcv::analysis
