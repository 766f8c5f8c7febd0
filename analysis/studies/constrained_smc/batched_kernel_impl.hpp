#pragma once
// The robot kernel's definition, included by the per-ISA translation units only. Each step does for
// all lanes what simulate() does for one run, in its order of operations (robot_lanes.hpp): the
// results differ from the scalar engine's only through xsimd's sin, cos and pow (a few ulp from libm).
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "analysis/studies/constrained_smc/batched_kernel.hpp"
#include "analysis/studies/constrained_smc/robot_lanes.hpp"

// Flattening inlines xsimd's sin, cos, log and exp into one function; under ASan (-O1) that one frame with
// its red zones made the batched campaigns three times slower (A -> B, 8 runs: 7.9 -> 21.6 s), so the
// sanitizer build keeps the calls (the same operations).
#if defined(__SANITIZE_ADDRESS__)
#define SMCV_FLATTEN_UNLESS_SANITIZED
#else
#define SMCV_FLATTEN_UNLESS_SANITIZED __attribute__((flatten))
#endif

namespace smcv::analysis::batched {

// One joint's per-move constants of simulate()'s monitors, per lane (each lane is on its own move).
template <class B>
struct JointLanes {
  B w, tau1, domain, sigma_M, rho, tf, er_M_hi, ydot_hi, er_M_value;
  B tol_index, tol_constraint, tol_domain, tol_rate, tol_er, tol_ydot;
  B ok_constraint, ok_domain, ok_rate, ok_er, ok_ydot;   // Tolerance::meaningful() as 1 / 0
  void set(std::size_t i, double w_j, const proofs_check::JointBounds& jb, const JointTolerances& t, double index) {
    set_lane(w, i, w_j), set_lane(tau1, i, jb.tau1.hi), set_lane(domain, i, jb.sigma_r_domain);
    set_lane(sigma_M, i, jb.sigma_r_M.hi), set_lane(rho, i, jb.rho.lo), set_lane(tf, i, jb.tf.hi);
    set_lane(er_M_hi, i, jb.er_M.hi), set_lane(ydot_hi, i, jb.ydot_bound.hi), set_lane(er_M_value, i, jb.er_M.value);
    set_lane(tol_index, i, index), set_lane(tol_constraint, i, t.constraint.value);
    set_lane(tol_domain, i, t.sigma_domain.value), set_lane(tol_rate, i, t.sigma_rate.value);
    set_lane(tol_er, i, t.er.value), set_lane(tol_ydot, i, t.ydot.value);
    set_lane(ok_constraint, i, t.constraint.meaningful()), set_lane(ok_domain, i, t.sigma_domain.meaningful());
    set_lane(ok_rate, i, t.sigma_rate.meaningful()), set_lane(ok_er, i, t.er.meaningful());
    set_lane(ok_ydot, i, t.ydot.meaningful());
  }
};

// Per-lane bookkeeping of the events (scalar; a move ends every few thousand steps).
struct LaneRun {
  std::size_t move = 0;
  SegmentResult segment;
  RunResult result;
  Worst reached;
  bool initial_ok = true;
  std::string detail;
};

template <class Arch>
void run(const Scenario& s, const ScenarioBounds& bounds, std::span<const RunSetup> setups,
         std::span<RunResult> results) {
  using B = typename Types<Arch>::B;
  using M = typename Types<Arch>::M;
  constexpr std::size_t N = Types<Arch>::N;
  const plants::TwoLinkParams& p = s.robot;   // nominal model = the truth's links, inertias, gravity
  const double dt = s.dt;
  const std::size_t n_moves = std::min(bounds.segments.size(), s.waypoints.size() - 1);

  RobotLanes<B> x{B(0.0), B(0.0), B(0.0), B(0.0)};
  B t(0.0), fv(0.0), fs(0.0), force_y(0.0), start(0.0), reached(-1.0);
  B tf_max(0.0), live(0.0), psi0(0.0), psi1(0.0), tau0(0.0), tau1(0.0);
  JointLanes<B> jl[2];
  WorstLanes<B, M> constraint, domain, rate, er, ydot;
  lanes::LaneScheduler<N, LaneRun> scheduler(setups.size());

  auto begin_move = [&](std::size_t i) {
    LaneRun& r = scheduler.book(i);
    const SegmentBounds& sb = bounds.segments[r.move];
    const double now = lane(t, i);
    r.segment = {sb.from, sb.to, now, -1, now};
    const core::Vec2 w = s.waypoints[r.move + 1].q;
    if (!s.pick_at.empty() && s.waypoints[r.move].name == s.pick_at)
      set_lane(force_y, i, setups[scheduler.run(i)].payload_kg * plants::kGravity);
    const plants::RobotState xi{{lane(x.q0, i), lane(x.q1, i)}, {lane(x.v0, i), lane(x.v1, i)}};
    const std::string outside = initial_box_violation(s, sb, w, xi);
    r.initial_ok &= outside.empty();
    r.detail += outside;
    for (int j = 0; j < 2; ++j)
      jl[j].set(i, w(j), sb.joints[static_cast<std::size_t>(j)], sb.tolerances[static_cast<std::size_t>(j)],
                static_cast<double>(2 * r.move + static_cast<std::size_t>(j)));
    set_lane(start, i, now), set_lane(reached, i, -1.0), set_lane(tf_max, i, sb.tf_max());
  };
  auto finish = [&](std::size_t i) {
    LaneRun& r = scheduler.book(i);
    RunResult& out = r.result;
    out.max_abs_psi = {lane(psi0, i), lane(psi1, i)};
    out.max_abs_tau = {lane(tau0, i), lane(tau1, i)};
    // Index 2 * move + joint: the tolerances of that move and joint.
    auto of = [&](Tolerance JointTolerances::*property) {
      return [&bounds, property](int k) {
        return bounds.segments[static_cast<std::size_t>(k / 2)].tolerances[static_cast<std::size_t>(k % 2)].*property;
      };
    };
    const RunMonitors m{constraint.worst(i, of(&JointTolerances::constraint)),
                        domain.worst(i, of(&JointTolerances::sigma_domain)),
                        rate.worst(i, of(&JointTolerances::sigma_rate)), er.worst(i, of(&JointTolerances::er)),
                        ydot.worst(i, of(&JointTolerances::ydot)), r.reached};
    finish_run(s, m, r.initial_ok, std::move(r.detail), out);
    results[scheduler.run(i)] = std::move(out);
  };
  auto start_run = [&](std::size_t i, std::size_t run) {   // false: nothing to simulate
    const RunSetup& u = setups[run];
    set_lane(x.q0, i, u.q0(0)), set_lane(x.q1, i, u.q0(1)), set_lane(x.v0, i, u.qd0(0)), set_lane(x.v1, i, u.qd0(1));
    set_lane(t, i, 0.0), set_lane(fv, i, u.truth.fv), set_lane(fs, i, u.truth.fs), set_lane(force_y, i, 0.0);
    set_lane(psi0, i, 0.0), set_lane(psi1, i, 0.0), set_lane(tau0, i, 0.0), set_lane(tau1, i, 0.0), set_lane(live, i, 1.0);
    for (auto* w : {&constraint, &domain, &rate, &er, &ydot}) w->reset(i);
    if (n_moves > 0) return begin_move(i), true;
    finish(i);   // simulate() gives the verdicts of an empty run
    return false;
  };
  auto idle = [&](std::size_t i) { set_lane(live, i, 0.0); };
  scheduler.fill(start_run, idle);

  const std::array<double, 2> alpha{controllers::alpha(s.joints[0]), controllers::alpha(s.joints[1])};
  // What depends on the positions alone, the links' trigonometry (shared by (5.152) and (5.147)) and the
  // terminal powers, is computed a step ahead: the Euler step advances q by dt q' before q'' is known, so
  // the next step's terms are evaluated while this step's law and dynamics run. The same operations on
  // the same values; where a move ends or a run starts, they are evaluated again. Flattened (with the
  // scheduling of CMakeLists.txt's smcv_batch_kernels: BM_SimulateBatch 14.6 -> 14.1 ns), so that the
  // compiler can interleave them with the step.
  struct PositionTerms {
    plants::LinkTrig<B> trig;
    std::array<controllers::TerminalPowers<B>, 2> pw;
  };
  auto position_terms = [&](const B& q0, const B& q1) SMCV_FLATTEN_UNLESS_SANITIZED {
    return PositionTerms{plants::link_trig(q0, q1), joint_powers<B>(s.joints, {jl[0].w - q0, jl[1].w - q1})};
  };
  PositionTerms now = position_terms(x.q0, x.q1);
  while (xsimd::any(live != B(0.0))) {
    const M on = live != B(0.0);
    const B e0 = jl[0].w - x.q0, e1 = jl[1].w - x.q1;
    // The bound (5.151) and its rate (5.166) of each joint.
    const B l0 = s.bound.value(e0), l1 = s.bound.value(e1);
    const LoopStep<B> step = closed_loop_step<B>(s.joints, alpha, p, now.trig, now.pw, {e0, e1}, {x.v0, x.v1}, {l0, l1},
                                                 {s.bound.rate(e0, x.v0), s.bound.rate(e1, x.v1)}, fv, fs, force_y);
    // The Euler step's positions (below) and their terms.
    PositionTerms next = position_terms(xsimd::select(on, x.q0 + dt * x.v0, x.q0), xsimd::select(on, x.q1 + dt * x.v1, x.q1));
    const B nu0 = step.nu[0], nu1 = step.nu[1], sig0 = step.sigma_r[0], sig1 = step.sigma_r[1];
    const B a0 = step.qdd[0], a1 = step.qdd[1];
    psi0 = xsimd::select(on, xsimd::max(psi0, xsimd::abs(a0 - nu0)), psi0);   // Gamma_j = 1 (5.154)-(5.155)
    psi1 = xsimd::select(on, xsimd::max(psi1, xsimd::abs(a1 - nu1)), psi1);
    tau0 = xsimd::select(on, xsimd::max(tau0, xsimd::abs(step.tau[0])), tau0);
    tau1 = xsimd::select(on, xsimd::max(tau1, xsimd::abs(step.tau[1])), tau1);
    const B ts = t - start;
    auto monitor = [&](const JointLanes<B>& j, const B& e, const B& v, const B& l, const B& sig) {
      const B abs_v = xsimd::abs(v), abs_sigma = xsimd::abs(sig);
      constraint.update(on, l, abs_v, t, j.tol_index, j.tol_constraint, j.ok_constraint);
      domain.update(on & (ts >= j.tau1), j.domain, abs_sigma, t, j.tol_index, j.tol_domain, j.ok_domain);
      rate.update(on & (abs_sigma > j.domain), j.sigma_M - j.rho * ts, abs_sigma, t, j.tol_index, j.tol_rate,
                  j.ok_rate);
      const M after_tf = on & (ts >= j.tf);
      er.update(after_tf, j.er_M_hi, xsimd::abs(e), t, j.tol_index, j.tol_er, j.ok_er);
      ydot.update(after_tf, j.ydot_hi, abs_v, t, j.tol_index, j.tol_ydot, j.ok_ydot);
    };
    monitor(jl[0], e0, x.v0, l0, sig0);
    monitor(jl[1], e1, x.v1, l1, sig1);
    // One interval with the torque held (sampled_loop.hpp's Euler).
    x = select(on, euler_step(x, RobotLanes<B>{x.v0, x.v1, a0, a1}, dt), x);
    t = xsimd::select(on, t + B(dt), t);
    const B ts_after = t - start;
    const M inside = (xsimd::abs(jl[0].w - x.q0) <= jl[0].er_M_value) & (xsimd::abs(jl[1].w - x.q1) <= jl[1].er_M_value);
    reached = xsimd::select(on & inside & (reached < B(0.0)), t, reached);
    const M held = (reached >= B(0.0)) & (t >= reached + B(s.hold_s));
    const M to_tf = s.run_to_tf ? M(ts_after >= tf_max + B(s.hold_s)) : M(true);
    const M ends = on & ((held & to_tf) | (ts_after >= B(s.max_segment_s)));
    lanes::for_each_lane(ends, [&](std::size_t i) {
      LaneRun& r = scheduler.book(i);
      const double now = lane(t, i), at = lane(reached, i), tf = lane(tf_max, i);
      r.segment.reached_at_s = at;
      r.segment.end_s = now;
      r.reached.update(tf, at < 0 ? kInf : at - r.segment.start_s, now, {dt, tf, "dt"});   // known to one dt
      r.result.segments.push_back(r.segment);
      if (++r.move < n_moves) return begin_move(i);
      finish(i);
      scheduler.refill(i, start_run, idle);
    });
    if (xsimd::any(ends)) next = position_terms(x.q0, x.q1);   // new waypoints, new runs
    now = next;
  }
}

}  // namespace smcv::analysis::batched

namespace smcv::analysis {

template <class Arch>
void BatchedKernel::operator()(Arch, const Scenario& s, const ScenarioBounds& bounds, std::span<const RunSetup> setups,
                               std::span<RunResult> results) const {
  batched::run<Arch>(s, bounds, setups, results);
}

}  // namespace smcv::analysis
