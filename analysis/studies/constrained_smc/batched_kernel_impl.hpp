#pragma once
// The batched kernel's definition, included by the per-ISA translation units only. Each step does
// for all lanes what simulate() does for one run, in its order of operations (these files are
// compiled with -ffp-contract=off, so that sums and products round as in the scalar code): the
// results differ from the scalar engine's only through xsimd's sin, cos and pow (1-2 ulp from libm).
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "analysis/studies/constrained_smc/batched_kernel.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"

namespace smcv::analysis::batched {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <class Arch>
struct Types {
  using B = xsimd::batch<double, Arch>;
  using M = xsimd::batch_bool<double, Arch>;
  static constexpr std::size_t N = B::size;
};

// Lane i of v set to x (events only: a run starting or a move ending).
template <class B>
void set_lane(B& v, std::size_t i, double x) {
  alignas(64) std::array<double, B::size> a;
  v.store_aligned(a.data());
  a[i] = x;
  v = B::load_aligned(a.data());
}
template <class B>
double lane(const B& v, std::size_t i) {
  alignas(64) std::array<double, B::size> a;
  v.store_aligned(a.data());
  return a[i];
}

template <class B, class M>
B sgn(const B& a) { return xsimd::select(a > B(0.0), B(1.0), xsimd::select(a < B(0.0), B(-1.0), B(0.0))); }
template <class B>
B sat(const B& a) { return xsimd::select(a >= B(1.0), B(1.0), xsimd::select(a <= B(-1.0), B(-1.0), a)); }   // (5.55)

// Worst (monitor.hpp) over lanes: the masked lanes take the update. The tolerance at the worst margin
// is kept as its index 2 * move + joint into ScenarioBounds (-1: none yet).
template <class B, class M>
struct WorstLanes {
  B margin = B(kInf), time = B(0.0), tolerance = B(-1.0), slack = B(kInf), ratio = B(-kInf);
  B seen = B(0.0), meaningful = B(1.0);
  void update(const M& mask, const B& bound, const B& value, const B& t, const B& tol_index, const B& tol_value,
              const B& tol_meaningful) {
    if (!xsimd::any(mask)) return;   // before t0 + tau1 or tf, most steps skip most monitors
    const B m = bound - value;
    seen = xsimd::select(mask, B(1.0), seen);
    const M better = mask & (m < margin);
    margin = xsimd::select(better, m, margin);
    time = xsimd::select(better, t, time);
    tolerance = xsimd::select(better, tol_index, tolerance);
    const B s = m + tol_value;
    slack = xsimd::select(mask & (s < slack), s, slack);
    meaningful = xsimd::select(mask, xsimd::min(meaningful, tol_meaningful), meaningful);
    const B r = value / bound;
    ratio = xsimd::select(mask & (bound > B(0.0)) & (r > ratio), r, ratio);
  }
  void reset(std::size_t i) {
    set_lane(margin, i, kInf), set_lane(time, i, 0.0), set_lane(tolerance, i, -1.0), set_lane(slack, i, kInf);
    set_lane(ratio, i, -kInf), set_lane(seen, i, 0.0), set_lane(meaningful, i, 1.0);
  }
  template <class Pick>
  Worst worst(std::size_t i, const ScenarioBounds& b, Pick pick) const {
    Worst w;
    w.margin = lane(margin, i), w.time = lane(time, i), w.seen = lane(seen, i) != 0.0;
    w.slack = lane(slack, i), w.meaningful = lane(meaningful, i) != 0.0;
    const double r = lane(ratio, i);
    w.ratio = r == -kInf ? std::numeric_limits<double>::quiet_NaN() : r;
    const auto k = static_cast<int>(lane(tolerance, i));
    if (k >= 0) w.tolerance = pick(b.segments[static_cast<std::size_t>(k / 2)].tolerances[static_cast<std::size_t>(k % 2)]);
    return w;
  }
};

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

// Algorithm 3 of one joint (Csmc::step, csmc_laws.hpp) over lanes: returns nu_j, sets sigma_r.
template <class B, class M>
[[gnu::always_inline]] inline B practical_law(const controllers::CsmcParams& p, const controllers::QuadraticBound& bound, const B& e,
                const B& qd, B& sigma) {
  const B phi = B(bound.a_c) * e * e + B(bound.b_c);
  const B l = xsimd::min(phi, B(bound.c_c));
  const B eta_dot = xsimd::select(phi <= B(bound.c_c), B(-2.0 * bound.a_c) * e * qd, B(0.0));   // (5.166)
  const B eta0 = l - B(p.eps_c[0]), eta1 = l - B(p.eps_c[1]);                                   // (5.165)
  // terminal_powers(): one pow for |er|^gamma and max(|er|, er_floor)^(gamma - 1).
  const B a = xsimd::abs(e);
  const B g = xsimd::pow(xsimd::max(a, B(p.er_floor)), B(p.gamma - 1.0));
  B sp = xsimd::copysign(a * g, e);
  const M tiny = a < B(p.er_floor);
  if (xsimd::any(tiny)) sp = xsimd::select(tiny, sgn<B, M>(e) * xsimd::pow(a, B(p.gamma)), sp);
  const double alpha = controllers::alpha(p);
  sigma = qd - B(alpha) * e - B(p.beta) * sp;                 // (5.39)
  const B gain = B(alpha) + B(p.beta * p.gamma) * g;
  const B sc0 = -eta0 + qd, sc1 = -eta1 - qd;                  // (5.35)
  const B sw = sat(sigma / B(p.eps_r));
  const B k = B(controllers::reaching_constant(p, p.mu_r));
  const B abs_qd = xsimd::abs(qd);
  const B speed_m = gain / B(p.Gamma_m) * abs_qd;
  const M same = qd * sgn<B, M>(sigma) >= B(0.0);
  const B u_r = xsimd::select(same, -sw * (k + speed_m), -sw * (k - gain / B(p.Gamma_M) * abs_qd));   // (5.56)
  const B rate = xsimd::abs(eta_dot) / B(p.Gamma_m);
  auto constraint = [&](int i, double s_ci, const B& sc) {      // (5.57)
    const B s = B(s_ci) * sat(sc / B(p.eps_c[i]));
    return u_r - s * (B(controllers::reaching_constant(p, p.mu_c[i])) + rate + s * u_r + speed_m);
  };
  B u = u_r;
  u = xsimd::select(sc0 > B(0.0), constraint(0, +1.0, sc0), u);
  u = xsimd::select(sc1 > B(0.0), constraint(1, -1.0, sc1), u);   // the last active branch wins, as Csmc::step
  return u;
}

// Per-lane bookkeeping of the events (scalar; a move ends every few thousand steps).
struct LaneRun {
  long run = -1;            // index into setups, -1: the lane is idle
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

  B q0(0.0), q1(0.0), v0(0.0), v1(0.0), t(0.0), fv(0.0), fs(0.0), force_y(0.0), start(0.0), reached(-1.0);
  B tf_max(0.0), live(0.0), psi0(0.0), psi1(0.0);
  JointLanes<B> jl[2];
  WorstLanes<B, M> constraint, domain, rate, er, ydot;
  std::array<LaneRun, N> lanes;
  std::size_t next = 0;

  auto begin_move = [&](std::size_t i) {
    LaneRun& r = lanes[i];
    const SegmentBounds& sb = bounds.segments[r.move];
    const double now = lane(t, i);
    r.segment = {sb.from, sb.to, now, -1, now};
    const core::Vec2 w = s.waypoints[r.move + 1].q;
    if (!s.pick_at.empty() && s.waypoints[r.move].name == s.pick_at)
      set_lane(force_y, i, setups[static_cast<std::size_t>(r.run)].payload_kg * plants::kGravity);
    const RobotState x{{lane(q0, i), lane(q1, i)}, {lane(v0, i), lane(v1, i)}};
    const std::string outside = initial_box_violation(s, sb, w, x);
    r.initial_ok &= outside.empty();
    r.detail += outside;
    for (int j = 0; j < 2; ++j)
      jl[j].set(i, w(j), sb.joints[static_cast<std::size_t>(j)], sb.tolerances[static_cast<std::size_t>(j)],
                static_cast<double>(2 * r.move + static_cast<std::size_t>(j)));
    set_lane(start, i, now), set_lane(reached, i, -1.0), set_lane(tf_max, i, sb.tf_max());
  };
  auto finish = [&](std::size_t i) {
    LaneRun& r = lanes[i];
    RunResult& out = r.result;
    out.max_abs_psi = {lane(psi0, i), lane(psi1, i)};
    const RunMonitors m{constraint.worst(i, bounds, [](const JointTolerances& x) { return x.constraint; }),
                        domain.worst(i, bounds, [](const JointTolerances& x) { return x.sigma_domain; }),
                        rate.worst(i, bounds, [](const JointTolerances& x) { return x.sigma_rate; }),
                        er.worst(i, bounds, [](const JointTolerances& x) { return x.er; }),
                        ydot.worst(i, bounds, [](const JointTolerances& x) { return x.ydot; }), r.reached};
    finish_run(s, m, r.initial_ok, std::move(r.detail), out);
    results[static_cast<std::size_t>(r.run)] = std::move(out);
  };
  auto load = [&](std::size_t i) {   // the next run into lane i, or the lane goes idle
    while (true) {
      if (next >= setups.size()) {
        lanes[i].run = -1;
        set_lane(live, i, 0.0);
        return;
      }
      const RunSetup& u = setups[next];
      lanes[i] = LaneRun{};
      lanes[i].run = static_cast<long>(next++);
      set_lane(q0, i, u.q0(0)), set_lane(q1, i, u.q0(1)), set_lane(v0, i, u.qd0(0)), set_lane(v1, i, u.qd0(1));
      set_lane(t, i, 0.0), set_lane(fv, i, u.truth.fv), set_lane(fs, i, u.truth.fs), set_lane(force_y, i, 0.0);
      set_lane(psi0, i, 0.0), set_lane(psi1, i, 0.0), set_lane(live, i, 1.0);
      for (auto* w : {&constraint, &domain, &rate, &er, &ydot}) w->reset(i);
      if (n_moves > 0) return begin_move(i);
      finish(i);   // nothing to simulate: simulate() gives the verdicts of an empty run
    }
  };
  for (std::size_t i = 0; i < N; ++i) load(i);

  const controllers::CsmcParams& c0 = s.joints[0];
  const controllers::CsmcParams& c1 = s.joints[1];
  while (xsimd::any(live != B(0.0))) {
    const M on = live != B(0.0);
    // joint_trig(q): shared by (5.152) and (5.147); cos(q1 + q2) by the addition theorem (within an ulp
    // or two of libm's cos of the sum, as the other functions are).
    const auto [s1, cq1] = xsimd::sincos(q0);
    const auto [s2, c2] = xsimd::sincos(q1);
    const B c12 = cq1 * c2 - s1 * s2;
    const B e0 = jl[0].w - q0, e1 = jl[1].w - q1;
    B sig0, sig1;
    const B nu0 = practical_law<B, M>(c0, s.bound, e0, v0, sig0);
    const B nu1 = practical_law<B, M>(c1, s.bound, e1, v1, sig1);
    // computed_torque (5.152) on the nominal model: C q' + g + B nu.
    const B h = B(-p.c1) * s2;
    const B cqd0 = h * v1 * v0 + h * (v0 + v1) * v1;
    const B cqd1 = -h * v0 * v0 + B(0.0) * v1;
    const B g0 = B(p.g1) * cq1 + B(p.g2) * c12, g1 = B(p.g2) * c12;
    const B b00 = B(p.b1) + B(p.b2) * c2, b01 = B(p.b3) + B(p.b4) * c2, b11 = B(p.b5);
    const B tau0 = cqd0 + g0 + (b00 * nu0 + b01 * nu1);
    const B tau1 = cqd1 + g1 + (b01 * nu0 + b11 * nu1);
    // acceleration (5.147) of the true robot: friction and payload of the lane's run.
    const B xi0 = force_y * (B(p.d1) * cq1 + B(p.d2) * c12), xi1 = force_y * (B(p.d2) * c12);
    const B ff0 = fv * v0 + fs * sgn<B, M>(v0), ff1 = fv * v1 + fs * sgn<B, M>(v1);
    const B rhs0 = tau0 + xi0 - cqd0 - ff0 - g0, rhs1 = tau1 + xi1 - cqd1 - ff1 - g1;
    const B det = b00 * b11 - b01 * b01;
    const B a0 = (b11 * rhs0 - b01 * rhs1) / det, a1 = (b00 * rhs1 - b01 * rhs0) / det;
    psi0 = xsimd::select(on, xsimd::max(psi0, xsimd::abs(a0 - nu0)), psi0);   // Gamma_j = 1 (5.154)-(5.155)
    psi1 = xsimd::select(on, xsimd::max(psi1, xsimd::abs(a1 - nu1)), psi1);
    const B ts = t - start;
    auto monitor = [&](const JointLanes<B>& j, const B& e, const B& v, const B& sig) {
      const B phi = B(s.bound.a_c) * e * e + B(s.bound.b_c);
      const B l = xsimd::min(phi, B(s.bound.c_c));
      const B abs_v = xsimd::abs(v), abs_sigma = xsimd::abs(sig);
      constraint.update(on, l, abs_v, t, j.tol_index, j.tol_constraint, j.ok_constraint);
      domain.update(on & (ts >= j.tau1), j.domain, abs_sigma, t, j.tol_index, j.tol_domain, j.ok_domain);
      rate.update(on & (abs_sigma > j.domain), j.sigma_M - j.rho * ts, abs_sigma, t, j.tol_index, j.tol_rate,
                  j.ok_rate);
      const M after_tf = on & (ts >= j.tf);
      er.update(after_tf, j.er_M_hi, xsimd::abs(e), t, j.tol_index, j.tol_er, j.ok_er);
      ydot.update(after_tf, j.ydot_hi, abs_v, t, j.tol_index, j.tol_ydot, j.ok_ydot);
    };
    monitor(jl[0], e0, v0, sig0);
    monitor(jl[1], e1, v1, sig1);
    // Euler with the torque held (integrator.hpp).
    q0 = xsimd::select(on, q0 + B(dt) * v0, q0);
    q1 = xsimd::select(on, q1 + B(dt) * v1, q1);
    v0 = xsimd::select(on, v0 + B(dt) * a0, v0);
    v1 = xsimd::select(on, v1 + B(dt) * a1, v1);
    t = xsimd::select(on, t + B(dt), t);
    const B ts_after = t - start;
    const M inside = (xsimd::abs(jl[0].w - q0) <= jl[0].er_M_value) & (xsimd::abs(jl[1].w - q1) <= jl[1].er_M_value);
    reached = xsimd::select(on & inside & (reached < B(0.0)), t, reached);
    const M held = (reached >= B(0.0)) & (t >= reached + B(s.hold_s));
    const M to_tf = s.run_to_tf ? M(ts_after >= tf_max + B(s.hold_s)) : M(true);
    const M ends = on & ((held & to_tf) | (ts_after >= B(s.max_segment_s)));
    if (!xsimd::any(ends)) continue;
    const B ending = xsimd::select(ends, B(1.0), B(0.0));
    for (std::size_t i = 0; i < N; ++i) {
      if (lane(ending, i) == 0.0) continue;
      LaneRun& r = lanes[i];
      const double now = lane(t, i), at = lane(reached, i), tf = lane(tf_max, i);
      r.segment.reached_at_s = at;
      r.segment.end_s = now;
      r.reached.update(tf, at < 0 ? kInf : at - r.segment.start_s, now, {dt, tf, "dt"});   // known to one dt
      r.result.segments.push_back(r.segment);
      if (++r.move < n_moves) {
        begin_move(i);
      } else {
        finish(i);
        load(i);
      }
    }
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
