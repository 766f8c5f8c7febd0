#pragma once
// The safety concept of Section 5.2 in closed loop: SafeRobotCsmc every dt, the true robot with
// payload and friction (Euler as in the thesis, or RK4), an obstacle moving along its plan. The
// monitor checks Theorem 19 and the claims of Theorem 20 / Proposition 21 at every step and the
// assumptions they rest on; the fastest robot point's speed is computed exactly along the links.
#include <string>
#include <vector>

#include "analysis/common/monitor.hpp"
#include "analysis/studies/hrc_safety/obstacle_motion.hpp"
#include "analysis/studies/hrc_safety/scenario.hpp"
#include "proofs_check/constrained_smc/psi_bound.hpp"
#include "proofs_check/safety/safety_bounds.hpp"

namespace smcv::analysis {

// The discretization tolerances of the monitored properties (what one sampling interval can change),
// from the rate bounds of proofs_check/constrained_smc/sampling_tolerance.hpp with |y'| <= l_high
// (Theorem 19), |eta'| <= m v_oc,M (5.218), and |y'| <= q'_M from entry + tau (5.238).
struct SafetyTolerances {
  std::array<Tolerance, 2> constraint;   // l - |q_j'| [rad/s]
  std::array<Tolerance, 2> qdot;         // q'_M - |q_j'| [rad/s]
  Tolerance speed;                       // v bound - fastest point speed [m/s]: (d1 + 2 d2) max_j qdot
  Tolerance exact_speed;                 // (5.264) is exact: floating-point rounding only [m/s]
};

struct SafetyScenarioBounds {
  std::vector<core::Hypothesis> hypotheses;   // Theorems 19-20 and Psi_M
  proofs_check::SafetyBounds theorem;
  SafetyTolerances tolerances;
  proofs_check::PsiBracket psi;
  proofs_check::OperatingBox psi_box;
  bool psi_certified = false;
};

// Throws core::InvalidParameter if `s` has no safety block.
SafetyScenarioBounds compute_safety_bounds(const SafetyScenario& s);

// Every tolerance not meaningful at the scenario's dt, one line each (as coarse_tolerances()).
std::vector<std::string> coarse_safety_tolerances(const SafetyScenarioBounds& b);

struct SafetyRunSetup {
  plants::TwoLinkParams truth;
  double payload_kg = 0;
  core::Vec2 q0, qd0;
  ObstaclePlan obstacle;
};

SafetyRunSetup nominal_safety_setup(const SafetyScenario& s);

struct SafetyTraceSample {
  double t;
  core::Vec2 q, qd, w, tau, psi, p_oc;
  double l;                 // contour-graph bound (5.198)
  double v_fastest;         // exact max robot point speed (5.273)
  double v_bound;           // max_j |q_j'| (d1 + 2 d2), (5.274)
  bool in_stop_zone;
  bool contact;
};

// Entry into / exit from S: the moments of Fig. 5.12.
struct StopEvent {
  double t;
  bool entry;
  core::Vec2 q, p_oc;
};

struct SafetyRunResult {
  std::vector<core::Verdict> verdicts;
  bool assumptions_hold = true;
  bool collided = false;
  double worst_collision_speed = 0;       // fastest robot point inside O over all contacts [m/s]
  std::vector<core::Vec2> contact_points; // robot point nearest the obstacle centre, per contact step
  std::vector<StopEvent> events;
  double longest_stay_s = 0;              // longest stay of p_oc in S
  double reached_at_s = -1;               // final waypoint reached within er_M (< 0: never)
  double end_s = 0;
  double worst_constraint_margin = 0;
  core::Vec2 max_abs_psi = core::Vec2::Zero();
  core::Vec2 max_abs_tau = core::Vec2::Zero();   // the largest torque the controller asked for [N m]
  std::vector<core::Vec2> obstacle_path;  // every 0.05 s
  std::vector<SafetyTraceSample> trace;
  bool passed() const;
};

SafetyRunResult simulate_safety(const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                                const SafetyRunSetup& setup, int trace_every = 0);

// The pieces simulate_safety() shares with the batched engine (safety_batched.hpp), so that both give
// one verdict for one run.
// The assumptions checked at t0 (p_oc(t0) outside S, |q'(t0)| <= l_low, b of (5.228)): empty if they
// hold, else their detail lines.
std::string safety_initial_violation(const SafetyScenario& s, const SafetyScenarioBounds& bounds, const core::Vec2& q0,
                                     const core::Vec2& qd0, const core::Vec2& p_oc0);
// The run's monitors, in the order of its verdicts (final_reach is set by finish_safety_run).
struct SafetyMonitors {
  Worst constraint, contact, contact_qdot, dwell_qdot, dwell_speed, exact_speed, final_reach;
};
// At the run's end (time t, joints q): end_s, (5.239) if the obstacle has left, Psi_M (5.156) and
// v_oc,M (5.196) and the torque limit against out.max_abs_psi, max_v_oc and max_abs_tau, the worst constraint margin and the verdicts.
void finish_safety_run(const SafetyScenario& s, const SafetyScenarioBounds& bounds, SafetyMonitors m, double max_v_oc,
                       bool obstacle_finished, const core::Vec2& q, double t, std::string detail, SafetyRunResult& out);

// Write a trace as CSV (SI units).
void write_safety_trace_csv(const SafetyRunResult& r, const std::string& path);

}  // namespace smcv::analysis
