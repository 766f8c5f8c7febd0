#pragma once
// MIMO computed-torque wrapper (5.152) on the nominal robot model: tau = C q' + g + B nu. The
// nominal model knows neither friction nor payload, so the closed loop is q''_j = Psi_j + nu_j
// (5.154)-(5.155) with Psi = B^-1 (xi - ff).
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::controllers {

// Generic in the scalar (core/math.hpp): double here, SIMD lanes in the batched kernels.
template <class T>
plants::Joints<T> computed_torque(const plants::TwoLinkParams& nominal, const plants::Trig<T>& t,
                                  const plants::Joints<T>& qd, const plants::Joints<T>& nu) {
  const plants::Joints<T> cqd = plants::coriolis_times_qd(nominal, t, qd), g = plants::gravity_of(nominal, t);
  const plants::Joints<T> bnu = plants::inertia_times(plants::inertia_of(nominal, t), nu);
  return {cqd[0] + g[0] + bnu[0], cqd[1] + g[1] + bnu[1]};
}
inline core::Vec2 computed_torque(const plants::TwoLinkParams& nominal, const plants::JointTrig& t,
                                  const core::Vec2& qd, const core::Vec2& nu) {
  const plants::Joints<double> tau = computed_torque(nominal, t, plants::Joints<double>{qd(0), qd(1)},
                                                     plants::Joints<double>{nu(0), nu(1)});
  return {tau[0], tau[1]};
}
inline core::Vec2 computed_torque(const plants::TwoLinkParams& nominal, const core::Vec2& q,
                                  const core::Vec2& qd, const core::Vec2& nu) {
  return computed_torque(nominal, plants::joint_trig(q), qd, nu);
}

}  // namespace smcv::controllers
