#pragma once
// The robot's closed loop on SIMD lanes, what the robot and safety kernels share (included by their
// per-ISA translation units only, compiled with -ffp-contract=off): the robot's state over lanes and
// one step of the closed loop. The laws, the dynamics and the trigonometry are the library's own
// templates (csmc_laws.hpp, computed_torque.hpp, two_link_robot.hpp) instantiated on xsimd batches
// (core/simd_math.hpp), one lane per run.
#include <array>

#include <xsimd/xsimd.hpp>

#include "analysis/common/lanes.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "controllers/constrained_smc/computed_torque.hpp"
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"
#include "core/simd_math.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::analysis::batched {

using lanes::kInf;
using lanes::lane;
using lanes::set_lane;
using lanes::Types;
using lanes::WorstLanes;

// The robot's state (q, q') over lanes: what sampled_loop.hpp's steps integrate.
template <class B>
struct RobotLanes {
  B q0, q1, v0, v1;
};
template <class B>
RobotLanes<B> operator+(const RobotLanes<B>& a, const RobotLanes<B>& b) {
  return {a.q0 + b.q0, a.q1 + b.q1, a.v0 + b.v0, a.v1 + b.v1};
}
template <class B>
RobotLanes<B> operator*(double h, const RobotLanes<B>& a) {
  return {h * a.q0, h * a.q1, h * a.v0, h * a.v1};
}
// The lanes set in `m` take a, the others keep b.
template <class B, class M>
RobotLanes<B> select(const M& m, const RobotLanes<B>& a, const RobotLanes<B>& b) {
  return {xsimd::select(m, a.q0, b.q0), xsimd::select(m, a.q1, b.q1), xsimd::select(m, a.v0, b.v0),
          xsimd::select(m, a.v1, b.v1)};
}

// Each joint's terminal powers of er_j (csmc_laws.hpp), what the law takes beside the velocities.
template <class B>
std::array<controllers::TerminalPowers<B>, 2> joint_powers(const std::array<controllers::CsmcParams, 2>& joints,
                                                           const std::array<B, 2>& e) {
  return {controllers::terminal_powers(e[0], joints[0].gamma, joints[0].er_floor),
          controllers::terminal_powers(e[1], joints[1].gamma, joints[1].er_floor)};
}

// One step of the robot's closed loop over lanes, as RobotCsmc::step, SafeRobotCsmc::step and the
// plant do it for one run: Algorithm 3 per joint (constrained_law) on eta_ci = l_j - eps_ci, (5.165),
// (5.216), with the bound's rate l_dot_j; the computed torque (5.152) on the nominal model and the true
// robot's accelerations (5.147) under it, with the lanes' friction and payload force (the links,
// inertias and gravity of `p`: nominal = truth). `trig` and `pw` are those of the positions, `pw` =
// joint_powers(joints, e).
template <class B>
struct LoopStep {
  std::array<B, 2> nu, sigma_r, tau, qdd;
};
template <class B>
[[gnu::always_inline]] inline LoopStep<B> closed_loop_step(const std::array<controllers::CsmcParams, 2>& joints,
                                                           const std::array<double, 2>& alpha, const plants::TwoLinkParams& p,
                                                           const plants::LinkTrig<B>& trig,
                                                           const std::array<controllers::TerminalPowers<B>, 2>& pw,
                                                           const std::array<B, 2>& e, const std::array<B, 2>& qd,
                                                           const std::array<B, 2>& l, const std::array<B, 2>& l_dot,
                                                           const B& fv, const B& fs, const B& force_y) {
  LoopStep<B> out;
  for (int j = 0; j < 2; ++j) {
    const auto& c = joints[j];
    const auto step = controllers::constrained_law<B>(
        c, alpha[j], false, e[j], qd[j], {controllers::eta_from_bound(l[j], c.eps_c[0]), controllers::eta_from_bound(l[j], c.eps_c[1])},
        {l_dot[j], l_dot[j]}, pw[j]);
    out.nu[j] = step.u, out.sigma_r[j] = step.sigma_r;
  }
  const plants::Trig<B> t = trig.joints();
  const plants::Joints<B> tau = controllers::computed_torque<B>(p, t, qd, out.nu);
  out.tau = {tau[0], tau[1]};
  out.qdd = plants::acceleration_of<B>(p, t, qd, tau, force_y, fv, fs);
  return out;
}

}  // namespace smcv::analysis::batched
