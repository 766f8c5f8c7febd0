#pragma once
// MIMO computed-torque wrapper (5.152) on the nominal robot model: tau = C q' + g + B nu. The
// nominal model knows neither friction nor payload, so the closed loop is q''_j = Psi_j + nu_j
// (5.154)-(5.155) with Psi = B^-1 (xi - ff).
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::controllers {

inline core::Vec2 computed_torque(const plants::TwoLinkParams& nominal, const plants::JointTrig& t,
                                  const core::Vec2& qd, const core::Vec2& nu) {
  return plants::coriolis(nominal, t, qd) * qd + plants::gravity(nominal, t) + plants::inertia(nominal, t) * nu;
}
inline core::Vec2 computed_torque(const plants::TwoLinkParams& nominal, const core::Vec2& q,
                                  const core::Vec2& qd, const core::Vec2& nu) {
  return computed_torque(nominal, plants::joint_trig(q), qd, nu);
}

}  // namespace smcv::controllers
