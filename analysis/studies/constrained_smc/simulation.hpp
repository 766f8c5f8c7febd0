#pragma once
// Sampled-data closed loop of Section 5.1.5: RobotCsmc runs every dt, its torque is held, the
// true robot (friction, payload) is integrated with Euler (as in the thesis) or RK4. Events: move
// to the next waypoint once both joint errors are inside er_M (and the hold time has passed),
// pick up the payload at its waypoint. A monitor evaluates the theorem properties at every step;
// a decimated trace keeps what the figures need.
#include <string>
#include <vector>

#include "plants/two_link_robot.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

struct RunSetup {
  plants::TwoLinkParams truth;    // friction of this run
  double payload_kg = 0;          // mass picked up at the scenario's pick_at
  core::Vec2 q0, qd0;
  // An additive joint acceleration, level k held on [k hold_s, (k + 1) hold_s), the last one to the
  // end; it enters Psi_j (5.155) and is monitored with it. Empty: none (the campaigns).
  std::vector<core::Vec2> disturbance;
  double disturbance_hold_s = 0;
};

// The nominal run of a scenario: its first waypoint, zero velocity, its own payload and friction.
RunSetup nominal_setup(const Scenario& s);

struct TraceSample {
  double t;
  core::Vec2 q, qd, w, tau, sigma_r, l, psi;
};

struct SegmentResult {
  std::string from, to;
  double start_s = 0;
  double reached_at_s = -1;       // < 0: not reached within max_segment_s
  double end_s = 0;
};

struct RunResult {
  std::vector<SegmentResult> segments;
  std::vector<core::Verdict> verdicts;
  double worst_constraint_margin = 0;   // min over time and joints of l - |q'| [rad/s]
  core::Vec2 max_abs_psi = core::Vec2::Zero();
  core::Vec2 max_abs_tau = core::Vec2::Zero();   // the largest torque the controller asked for [N m]
  bool assumptions_hold = true;
  std::vector<TraceSample> trace;       // every `trace_every`-th step
  bool passed() const;
};

RunResult simulate(const Scenario& s, const ScenarioBounds& bounds, const RunSetup& setup,
                   int trace_every = 0);

// The pieces simulate() shares with the batched engine (batched_simulation.hpp), so that both give
// one verdict for one run.
// Theorem 14 holds for a move only if its state x starts inside the assumed initial box
// (5.115)-(5.116): empty if it does, else one detail line per joint outside.
std::string initial_box_violation(const Scenario& s, const SegmentBounds& sb, const core::Vec2& w,
                                  const plants::RobotState& x);
// The run's monitors, in the order of its verdicts.
struct RunMonitors {
  Worst constraint, sigma_domain, sigma_rate, er_domain, ydot_bound, reached;
};
// The torque limit robot.tau_max_Nm against the largest torques a run asked for: empty if within it,
// else one detail line per joint over it (a run over the limit fails its assumptions).
std::string torque_limit_violation(const Scenario& s, const core::Vec2& max_abs_tau);
// Psi_M (5.156) and the torque limit against out.max_abs_psi and max_abs_tau, the assumptions, the worst
// constraint margin and the verdicts.
void finish_run(const Scenario& s, const RunMonitors& m, bool initial_ok, std::string assumption_detail,
                RunResult& out);

// Write a trace as CSV (SI units).
void write_trace_csv(const RunResult& r, const std::string& path);

}  // namespace smcv::analysis
