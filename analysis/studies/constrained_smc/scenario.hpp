#pragma once
// Robot scenarios of Section 5.1 (scenarios/*.yaml, format in scenarios/README.md): waypoints,
// payload, constraint bound (5.151), controller parameters (Table 5.3), initial set, simulation and
// campaign settings, and the thesis's values for comparison. Unknown or missing keys, NaN,
// non-positive widths and unreachable waypoints throw core::InvalidParameter.
#include <array>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/sampled_loop.hpp"
#include "analysis/common/scenario_schema.hpp"
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_params.hpp"
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::analysis {

struct Waypoint {
  std::string name;
  core::Vec2 xy;   // [m]
  core::Vec2 q;    // joint angles by inverse kinematics [rad]
};

using Range = std::array<double, 2>;

struct Scenario {
  std::string name;
  std::string description;
  plants::TwoLinkParams robot;                  // the true plant (Table 5.1 + overrides)
  core::Vec2 tau_max = core::Vec2::Constant(std::numeric_limits<double>::infinity());   // |tau_j| limit [N m]
  std::vector<Waypoint> waypoints;              // visited in order
  double payload_kg = 0;                        // mass picked up at `pick_at`
  std::string pick_at;                          // waypoint name, empty: no payload
  controllers::QuadraticBound bound;            // (5.151)
  std::array<controllers::CsmcParams, 2> joints;
  std::array<double, 2> mu_e_fraction{0.01, 0.01};   // mu_e = fraction eta_m sqrt2 (Prop. 16)
  core::Vec2 q_halfwidth = core::Vec2::Zero();       // initial box around the first waypoint [rad]
  core::Vec2 qdot_halfwidth = core::Vec2::Zero();    // |q'(t0)| <= [rad/s]
  double dt = 1e-4;                             // sampling time [s]
  Integration integration = Integration::kEuler;   // Euler (thesis) or RK4
  double hold_s = 0.5;                          // time kept after reaching before moving on
  bool run_to_tf = true;                        // extend every segment to its guaranteed tf
  double max_segment_s = 120;
  // Monte-Carlo ranges
  Range payload_range{0, 0}, fv_range{0.2, 0.2}, fs_range{0.4, 0.4};
  double q0_perturb = 0;                        // [rad], added to the initial box
  unsigned long long seed = 1;
  nlohmann::json thesis;                        // the thesis's values, for the report only
};

// The Table 5.3 fields of a `controller:` block (Algorithms 2-3), in the units of the controlled
// output y (rad for the robot's joints); without Psi_M, Gamma_m, Gamma_M when `plant_bounds` is false
// (a study that takes them from its plant block).
std::vector<schema::Field> csmc_fields(bool plant_bounds);
// mu_e_fraction: mu_e = fraction eta_m sqrt2 (5.102).
schema::Field mu_e_fraction_field();
// The declared Table 5.3 fields of `n` into CsmcParams (kCsmcFields binds names to members); the
// undeclared ones keep their value in `p`. Every structural rule of check() names the block.
controllers::CsmcParams read_csmc(const schema::Reader& n, controllers::CsmcParams p = {});

// A `kind: constrained_smc` file: the robot task and the bound (5.151) of `constraints:`.
const schema::Section& constrained_smc_schema();
Scenario load_scenario(const std::string& path);

// The top-level keys every two-link robot scenario shares (robot, waypoints, payload, controller,
// initial, simulation, campaign, thesis), and their reader: a study's own top level declares these
// plus its own keys, calls read_robot_task, then reads its own blocks.
std::vector<schema::Field> robot_task_fields();
Scenario read_robot_task(const schema::Reader& top);

// The most sampling steps one run can take: every move runs at most max_segment_s (simulation.cpp).
double steps_per_run(const Scenario& s);

// The scenario as a campaign sees it: initial box widened by the perturbation.
Scenario campaign_view(const Scenario& s);

}  // namespace smcv::analysis
