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
#include <array>
#include <cmath>
#include <optional>

#include "core/math.hpp"
#include "core/types.hpp"

namespace smcv::plants {

// The robot's state: joint angles q and velocities q' [rad, rad/s].
struct RobotState {
  core::Vec2 q, qd;
};
// (q, q') as a vector, for the integration rules (analysis/common/sampled_loop.hpp).
inline RobotState operator+(const RobotState& a, const RobotState& b) { return {a.q + b.q, a.qd + b.qd}; }
inline RobotState operator*(double h, const RobotState& a) { return {h * a.q, h * a.qd}; }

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
template <class T>
struct Trig {
  T c1, c2, s2, c12;
};
using JointTrig = Trig<double>;
inline JointTrig joint_trig(const core::Vec2& q) {
  return {std::cos(q(0)), std::cos(q(1)), std::sin(q(1)), std::cos(q(0) + q(1))};
}

// cos and sin of both joints and of q1 + q2, from two sincos: the sum's by the addition theorems,
// within an ulp or two of libm's value of the sum. The links' geometry (5.212)-(5.214) needs them all;
// the dynamics take joints(). Generic in the scalar; the batched kernels evaluate it on their lanes.
template <class T>
struct LinkTrig {
  T c1, s1, c2, s2, c12, s12;
  Trig<T> joints() const { return {c1, c2, s2, c12}; }
};
template <class T>
LinkTrig<T> link_trig(const T& q1, const T& q2) {
  const auto [s1, c1] = core::sincos(q1);
  const auto [s2, c2] = core::sincos(q2);
  return {c1, s1, c2, s2, c1 * c2 - s1 * s2, s1 * c2 + c1 * s2};
}

// The terms of (5.147), written once for every scalar type T (double here, SIMD lanes in the batched
// kernels; core/math.hpp): a joint vector is std::array<T, 2>, the symmetric B(q) its three entries.
template <class T>
using Joints = std::array<T, 2>;
template <class T>
struct Inertia {   // B(q) = [[b11, b12], [b12, b22]]
  T b11, b12, b22;
};
template <class T>
Inertia<T> inertia_of(const TwoLinkParams& p, const Trig<T>& t) {
  return {T(p.b1) + T(p.b2) * t.c2, T(p.b3) + T(p.b4) * t.c2, T(p.b5)};
}
template <class T>
Joints<T> inertia_times(const Inertia<T>& b, const Joints<T>& v) {   // B(q) v
  return {b.b11 * v[0] + b.b12 * v[1], b.b12 * v[0] + b.b22 * v[1]};
}
// C(q, q') row by row; the (1,1) entry corrected, see above.
template <class T>
std::array<T, 4> coriolis_entries(const TwoLinkParams& p, const Trig<T>& t, const Joints<T>& qd) {
  const T h = T(-p.c1) * t.s2;
  return {h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], T(0.0)};
}
template <class T>
Joints<T> coriolis_times_qd(const TwoLinkParams& p, const Trig<T>& t, const Joints<T>& qd) {   // C(q, q') q'
  const std::array<T, 4> c = coriolis_entries(p, t, qd);
  return {c[0] * qd[0] + c[1] * qd[1], c[2] * qd[0] + c[3] * qd[1]};
}
template <class T>
Joints<T> gravity_of(const TwoLinkParams& p, const Trig<T>& t) {                                 // g(q)
  return {T(p.g1) * t.c1 + T(p.g2) * t.c12, T(p.g2) * t.c12};
}
template <class T>
Joints<T> payload_torque_of(const TwoLinkParams& p, const Trig<T>& t, const T& force_y) {        // xi(q,Fy)
  return {force_y * (T(p.d1) * t.c1 + T(p.d2) * t.c12), force_y * (T(p.d2) * t.c12)};
}
template <class T>
Joints<T> friction_of(const T& fv, const T& fs, const Joints<T>& qd) {                            // ff(q')
  return {fv * qd[0] + fs * core::sgn(qd[0]), fv * qd[1] + fs * core::sgn(qd[1])};
}
// q'' from (5.147) for the torque tau, with the viscous and static friction fv, fs: B(q) q'' = rhs
// solved in closed form (B is 2 x 2 and SPD for Table 5.1, tested; det B > 0), never inverted.
template <class T>
Joints<T> acceleration_of(const TwoLinkParams& p, const Trig<T>& t, const Joints<T>& qd, const Joints<T>& tau,
                          const T& force_y, const T& fv, const T& fs) {
  const Joints<T> xi = payload_torque_of(p, t, force_y), cqd = coriolis_times_qd(p, t, qd);
  const Joints<T> ff = friction_of(fv, fs, qd), g = gravity_of(p, t);
  const T rhs0 = tau[0] + xi[0] - cqd[0] - ff[0] - g[0], rhs1 = tau[1] + xi[1] - cqd[1] - ff[1] - g[1];
  const Inertia<T> b = inertia_of(p, t);
  const T det = b.b11 * b.b22 - b.b12 * b.b12;
  return {(b.b22 * rhs0 - b.b12 * rhs1) / det, (b.b11 * rhs1 - b.b12 * rhs0) / det};
}

// The same terms as Eigen matrices and vectors of doubles.
inline core::Mat2 inertia(const TwoLinkParams& p, const JointTrig& t) {                    // B(q)
  const Inertia<double> i = inertia_of(p, t);
  core::Mat2 b;
  b << i.b11, i.b12, i.b12, i.b22;
  return b;
}
inline core::Mat2 coriolis(const TwoLinkParams& p, const JointTrig& t, const core::Vec2& qd) {   // C(q,q')
  const std::array<double, 4> e = coriolis_entries(p, t, Joints<double>{qd(0), qd(1)});
  core::Mat2 c;
  c << e[0], e[1], e[2], e[3];
  return c;
}
inline core::Vec2 gravity(const TwoLinkParams& p, const JointTrig& t) {                    // g(q)
  const Joints<double> g = gravity_of(p, t);
  return {g[0], g[1]};
}
inline core::Vec2 payload_torque(const TwoLinkParams& p, const JointTrig& t, double force_y) {   // xi(q,Fy)
  const Joints<double> xi = payload_torque_of(p, t, force_y);
  return {xi[0], xi[1]};
}
inline core::Vec2 friction(const TwoLinkParams& p, const core::Vec2& qd) {                 // ff(q')
  const Joints<double> f = friction_of(p.fv, p.fs, Joints<double>{qd(0), qd(1)});
  return {f[0], f[1]};
}

// The same terms at q.
inline core::Mat2 inertia(const TwoLinkParams& p, const core::Vec2& q) { return inertia(p, joint_trig(q)); }
inline core::Mat2 coriolis(const TwoLinkParams& p, const core::Vec2& q, const core::Vec2& qd) {
  return coriolis(p, joint_trig(q), qd);
}
inline core::Vec2 gravity(const TwoLinkParams& p, const core::Vec2& q) { return gravity(p, joint_trig(q)); }
inline core::Vec2 payload_torque(const TwoLinkParams& p, const core::Vec2& q, double force_y) {
  return payload_torque(p, joint_trig(q), force_y);
}

// q'' from (5.147) for the given torque, with the friction of `p` (acceleration_of).
inline core::Vec2 acceleration(const TwoLinkParams& p, const JointTrig& t, const core::Vec2& qd,
                               const core::Vec2& tau, double force_y) {
  const Joints<double> a = acceleration_of(p, t, Joints<double>{qd(0), qd(1)}, Joints<double>{tau(0), tau(1)}, force_y, p.fv, p.fs);
  return {a[0], a[1]};
}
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
