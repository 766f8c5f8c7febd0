#pragma once
// What the batched kernels share (included by the per-ISA translation units only, compiled with
// -ffp-contract=off): lane access for events, sgn / sat, the masked Worst monitor, Algorithm 3 of one
// joint and the two-link robot's computed torque and dynamics on xsimd batches, each in the order
// of operations of its scalar counterpart.
#include <array>
#include <cmath>
#include <limits>

#include <xsimd/xsimd.hpp>

#include "analysis/common/monitor.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"
#include "plants/two_link_robot.hpp"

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

template <class B>
B sgn(const B& a) { return xsimd::select(a > B(0.0), B(1.0), xsimd::select(a < B(0.0), B(-1.0), B(0.0))); }
template <class B>
B sat(const B& a) { return xsimd::select(a >= B(1.0), B(1.0), xsimd::select(a <= B(-1.0), B(-1.0), a)); }   // (5.55)

// Worst (monitor.hpp) over lanes: the masked lanes take the update. The tolerance at the worst margin
// is kept as an index the kernel gives its tolerances (-1: none yet).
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
  // Lane i as a Worst; `tolerance_of(index)` is the Tolerance an index stands for.
  template <class Lookup>
  Worst worst(std::size_t i, Lookup tolerance_of) const {
    Worst w;
    w.margin = lane(margin, i), w.time = lane(time, i), w.seen = lane(seen, i) != 0.0;
    w.slack = lane(slack, i), w.meaningful = lane(meaningful, i) != 0.0;
    const double r = lane(ratio, i);
    w.ratio = r == -kInf ? std::numeric_limits<double>::quiet_NaN() : r;
    const auto k = static_cast<int>(lane(tolerance, i));
    if (k >= 0) w.tolerance = tolerance_of(k);
    return w;
  }
};

// Algorithm 3 of one joint (Csmc::step, csmc_laws.hpp) over lanes with the bound l and its rate
// eta_dot (eta_ci = l - eps_ci, (5.165), (5.216)): returns nu_j, sets sigma_r.
template <class B, class M>
[[gnu::always_inline]] inline B practical_law(const controllers::CsmcParams& p, const B& l, const B& eta_dot,
                                              const B& e, const B& qd, B& sigma) {
  const B eta0 = l - B(p.eps_c[0]), eta1 = l - B(p.eps_c[1]);
  // terminal_powers(): one pow for |er|^gamma and max(|er|, er_floor)^(gamma - 1).
  const B a = xsimd::abs(e);
  const B g = xsimd::pow(xsimd::max(a, B(p.er_floor)), B(p.gamma - 1.0));
  B sp = xsimd::copysign(a * g, e);
  const M tiny = a < B(p.er_floor);
  if (xsimd::any(tiny)) sp = xsimd::select(tiny, sgn(e) * xsimd::pow(a, B(p.gamma)), sp);
  const double alpha = controllers::alpha(p);
  sigma = qd - B(alpha) * e - B(p.beta) * sp;                 // (5.39)
  const B gain = B(alpha) + B(p.beta * p.gamma) * g;
  const B sc0 = -eta0 + qd, sc1 = -eta1 - qd;                  // (5.35)
  const B sw = sat(sigma / B(p.eps_r));
  const B k = B(controllers::reaching_constant(p, p.mu_r));
  const B abs_qd = xsimd::abs(qd);
  const B speed_m = gain / B(p.Gamma_m) * abs_qd;
  const M same = qd * sgn(sigma) >= B(0.0);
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

// joint_trig(q) over lanes, with sin(q1) and sin(q1 + q2) for the links (5.212)-(5.214); cos and sin
// of q1 + q2 by the addition theorems (within an ulp or two of libm's of the sum, as the others are).
template <class B>
struct TrigLanes {
  B c1, s1, c2, s2, c12, s12;
};
template <class B>
[[gnu::always_inline]] inline TrigLanes<B> trig_lanes(const B& q1, const B& q2) {
  const auto [s1, c1] = xsimd::sincos(q1);
  const auto [s2, c2] = xsimd::sincos(q2);
  return {c1, s1, c2, s2, c1 * c2 - s1 * s2, s1 * c2 + c1 * s2};
}

// The joint accelerations of the true robot (5.147) under the computed torque (5.152) of nu on the
// nominal model, as computed_torque() and plants::acceleration() (closed-form 2 x 2 solve): the
// links, inertias and gravity of `p` (nominal = truth), the lanes' friction fv, fs and payload force.
template <class B, class M>
[[gnu::always_inline]] inline std::array<B, 2> robot_acceleration(const plants::TwoLinkParams& p, const TrigLanes<B>& t,
                                                                  const B& v0, const B& v1, const B& nu0, const B& nu1,
                                                                  const B& fv, const B& fs, const B& force_y) {
  const B h = B(-p.c1) * t.s2;                        // C(q, q') q'
  const B cqd0 = h * v1 * v0 + h * (v0 + v1) * v1;
  const B cqd1 = -h * v0 * v0 + B(0.0) * v1;
  const B g0 = B(p.g1) * t.c1 + B(p.g2) * t.c12, g1 = B(p.g2) * t.c12;
  const B b00 = B(p.b1) + B(p.b2) * t.c2, b01 = B(p.b3) + B(p.b4) * t.c2, b11 = B(p.b5);
  const B tau0 = cqd0 + g0 + (b00 * nu0 + b01 * nu1);   // (5.152)
  const B tau1 = cqd1 + g1 + (b01 * nu0 + b11 * nu1);
  const B xi0 = force_y * (B(p.d1) * t.c1 + B(p.d2) * t.c12), xi1 = force_y * (B(p.d2) * t.c12);
  const B ff0 = fv * v0 + fs * sgn(v0), ff1 = fv * v1 + fs * sgn(v1);
  const B rhs0 = tau0 + xi0 - cqd0 - ff0 - g0, rhs1 = tau1 + xi1 - cqd1 - ff1 - g1;
  const B det = b00 * b11 - b01 * b01;
  return {(b11 * rhs0 - b01 * rhs1) / det, (b00 * rhs1 - b01 * rhs0) / det};
}

}  // namespace smcv::analysis::batched
