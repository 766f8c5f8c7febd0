#pragma once
// One sampling interval of the robot's sampled-data loop with the torque held: explicit Euler (as in
// the thesis) or classical RK4. `accel(state)` returns q'' for the held torque.
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::analysis {

// `qdd` is accel(x), already computed by the caller for its monitor.
template <class Accel>
void integrate_step(plants::RobotState& x, const core::Vec2& qdd, double dt, bool rk4, Accel&& accel) {
  if (!rk4) {
    x.q += dt * x.qd;
    x.qd += dt * qdd;
    return;
  }
  const plants::RobotState k1{x.qd, qdd};
  const plants::RobotState x2{x.q + 0.5 * dt * k1.q, x.qd + 0.5 * dt * k1.qd};
  const plants::RobotState k2{x2.qd, accel(x2)};
  const plants::RobotState x3{x.q + 0.5 * dt * k2.q, x.qd + 0.5 * dt * k2.qd};
  const plants::RobotState k3{x3.qd, accel(x3)};
  const plants::RobotState x4{x.q + dt * k3.q, x.qd + dt * k3.qd};
  const plants::RobotState k4{x4.qd, accel(x4)};
  x.q += dt / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
  x.qd += dt / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
}

}  // namespace smcv::analysis
