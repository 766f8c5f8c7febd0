#pragma once
// What the batched kernels share (included by the per-ISA translation units only, compiled with
// -ffp-contract=off): lane access for events, the masked Worst monitor and one step of the robot's
// closed loop. The laws, the dynamics and the trigonometry are the library's own templates
// (csmc_laws.hpp, computed_torque.hpp, two_link_robot.hpp) instantiated on xsimd batches
// (core/simd_math.hpp), one lane per run.
#include <array>
#include <cmath>
#include <limits>

#include <xsimd/xsimd.hpp>

#include "analysis/common/monitor.hpp"
#include "controllers/constrained_smc/computed_torque.hpp"
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"
#include "core/simd_math.hpp"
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

// One step of the robot's closed loop over lanes, as RobotCsmc::step, SafeRobotCsmc::step and the
// plant do it for one run: Algorithm 3 per joint (constrained_law) on eta_ci = l_j - eps_ci, (5.165),
// (5.216), with the bound's rate l_dot_j; the computed torque (5.152) on the nominal model and the true
// robot's accelerations (5.147) under it, with the lanes' friction and payload force (the links,
// inertias and gravity of `p`: nominal = truth).
template <class B>
struct LoopStep {
  std::array<B, 2> nu, sigma_r, qdd;
};
template <class B>
[[gnu::always_inline]] inline LoopStep<B> closed_loop_step(const std::array<controllers::CsmcParams, 2>& joints,
                                                           const std::array<double, 2>& alpha, const plants::TwoLinkParams& p,
                                                           const plants::LinkTrig<B>& trig, const std::array<B, 2>& e,
                                                           const std::array<B, 2>& qd, const std::array<B, 2>& l,
                                                           const std::array<B, 2>& l_dot, const B& fv, const B& fs,
                                                           const B& force_y) {
  LoopStep<B> out;
  for (int j = 0; j < 2; ++j) {
    const auto& c = joints[j];
    const auto step = controllers::constrained_law<B>(
        c, alpha[j], false, e[j], qd[j], {controllers::eta_from_bound(l[j], c.eps_c[0]), controllers::eta_from_bound(l[j], c.eps_c[1])},
        {l_dot[j], l_dot[j]});
    out.nu[j] = step.u, out.sigma_r[j] = step.sigma_r;
  }
  const plants::Trig<B> t = trig.joints();
  const plants::Joints<B> tau = controllers::computed_torque<B>(p, t, qd, out.nu);
  out.qdd = plants::acceleration_of<B>(p, t, qd, tau, force_y, fv, fs);
  return out;
}

}  // namespace smcv::analysis::batched
