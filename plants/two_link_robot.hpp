#pragma once
// Two-link robot with rotary joints, thesis (5.147)-(5.149), parameters of Table 5.1.
//
//   B(q) q'' + C(q, q') q' + fv q' + fs sgn(q') + g(q) = tau + xi(q, Fy)            (5.147)
//
// C(q, q') as printed in the thesis is -c1 sin(q2) [[q1', q1' + q2'], [-q1', 0]]. With that (1,1)
// entry B' - 2C is not skew-symmetric and energy is not conserved (tests/test_two_link_robot.cpp
// shows both). The Christoffel symbols of B(q) give q2' in the (1,1) entry (b2 = 2 b4 = 2 c1), which
// passes both tests; this model uses that corrected matrix.
//
// xi(q, Fy) is implemented with the sign printed in (5.147): +Fy [d1 cos q1 + d2 cos(q1+q2); ...].
#include <cmath>
#include <optional>

#include "core/types.hpp"

namespace smcv::plants {

struct TwoLinkParams {   // Table 5.1
  double b1 = 131.5;     // inertia [kg m^2/rad]
  double b2 = 6.0;
  double b3 = 13.0;
  double b4 = 3.0;
  double b5 = 112.0;
  double c1 = 3.0;       // Coriolis coefficient [kg m^2/rad^2]
  double g1 = 309.0;     // gravity moments [kg m^2/s^2]
  double g2 = 98.1;
  double fv = 0.2;       // viscous friction [kg m^2/(s rad)]
  double fs = 0.4;       // static friction [kg m^2/s^2]
  double d1 = 0.6;       // link lengths [m]
  double d2 = 0.4;
};

constexpr double kGravity = 9.81;  // [m/s^2], Fy = m * 9.81 (Section 5.1.5)

// The trigonometry of a configuration that every term of (5.147) and the computed torque (5.152)
// share: cos q1, cos q2, sin q2, cos(q1 + q2). One evaluation per step serves controller and plant.
struct JointTrig {
  double c1, c2, s2, c12;
};
inline JointTrig joint_trig(const core::Vec2& q) {
  return {std::cos(q(0)), std::cos(q(1)), std::sin(q(1)), std::cos(q(0) + q(1))};
}

// The terms of (5.147), each a free function of the configuration (given by its trigonometry).
inline core::Mat2 inertia(const TwoLinkParams& p, const JointTrig& t) {                    // B(q)
  core::Mat2 b;
  b << p.b1 + p.b2 * t.c2, p.b3 + p.b4 * t.c2, p.b3 + p.b4 * t.c2, p.b5;
  return b;
}
inline core::Mat2 coriolis(const TwoLinkParams& p, const JointTrig& t, const core::Vec2& qd) {   // C(q,q')
  const double h = -p.c1 * t.s2;
  core::Mat2 c;
  c << h * qd(1), h * (qd(0) + qd(1)), -h * qd(0), 0.0;   // (1,1) entry corrected, see above
  return c;
}
inline core::Vec2 gravity(const TwoLinkParams& p, const JointTrig& t) {                    // g(q)
  return {p.g1 * t.c1 + p.g2 * t.c12, p.g2 * t.c12};
}
inline core::Vec2 payload_torque(const TwoLinkParams& p, const JointTrig& t, double force_y) {   // xi(q,Fy)
  return force_y * core::Vec2(p.d1 * t.c1 + p.d2 * t.c12, p.d2 * t.c12);
}
core::Vec2 friction(const TwoLinkParams& p, const core::Vec2& qd);                        // ff(q')

// The same terms at q.
inline core::Mat2 inertia(const TwoLinkParams& p, const core::Vec2& q) { return inertia(p, joint_trig(q)); }
inline core::Mat2 coriolis(const TwoLinkParams& p, const core::Vec2& q, const core::Vec2& qd) {
  return coriolis(p, joint_trig(q), qd);
}
inline core::Vec2 gravity(const TwoLinkParams& p, const core::Vec2& q) { return gravity(p, joint_trig(q)); }
inline core::Vec2 payload_torque(const TwoLinkParams& p, const core::Vec2& q, double force_y) {
  return payload_torque(p, joint_trig(q), force_y);
}

// q'' from (5.147) for the given torque: B(q) q'' = rhs solved in closed form (B is 2 x 2 and SPD
// for Table 5.1, tested; det B > 0), never inverted as a matrix.
core::Vec2 acceleration(const TwoLinkParams& p, const JointTrig& t, const core::Vec2& qd,
                        const core::Vec2& tau, double force_y);
inline core::Vec2 acceleration(const TwoLinkParams& p, const core::Vec2& q, const core::Vec2& qd,
                               const core::Vec2& tau, double force_y) {
  return acceleration(p, joint_trig(q), qd, tau, force_y);
}

// Kinetic plus potential energy; U(q) = g1 sin q1 + g2 sin(q1 + q2) has gradient g(q).
double energy(const TwoLinkParams& p, const core::Vec2& q, const core::Vec2& qd);

// End-effector position (5.149).
core::Vec2 forward_kinematics(const TwoLinkParams& p, const core::Vec2& q);

// Joint angles reaching `xy`, on the branch q2 <= 0 used by Table 5.2 (or q2 >= 0, which Table 5.4
// uses for WP-B); empty when out of reach.
std::optional<core::Vec2> inverse_kinematics(const TwoLinkParams& p, const core::Vec2& xy,
                                             bool q2_positive = false);

}  // namespace smcv::plants
