#include "plants/two_link_robot.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

#include "core/math.hpp"

namespace smcv::plants {

using core::Mat2;
using core::Vec2;

Mat2 inertia(const TwoLinkParams& p, const Vec2& q) {
  const double c2 = std::cos(q(1));
  Mat2 b;
  b << p.b1 + p.b2 * c2, p.b3 + p.b4 * c2, p.b3 + p.b4 * c2, p.b5;
  return b;
}

Mat2 coriolis(const TwoLinkParams& p, const Vec2& q, const Vec2& qd) {
  const double h = -p.c1 * std::sin(q(1));
  Mat2 c;
  c << h * qd(1), h * (qd(0) + qd(1)), -h * qd(0), 0.0;  // (1,1) entry corrected, see header
  return c;
}

Vec2 gravity(const TwoLinkParams& p, const Vec2& q) {
  const double c12 = std::cos(q(0) + q(1));
  return {p.g1 * std::cos(q(0)) + p.g2 * c12, p.g2 * c12};
}

Vec2 friction(const TwoLinkParams& p, const Vec2& qd) {
  return {p.fv * qd(0) + p.fs * core::sgn(qd(0)), p.fv * qd(1) + p.fs * core::sgn(qd(1))};
}

Vec2 payload_torque(const TwoLinkParams& p, const Vec2& q, double force_y) {
  const double c12 = std::cos(q(0) + q(1));
  return force_y * Vec2(p.d1 * std::cos(q(0)) + p.d2 * c12, p.d2 * c12);
}

Vec2 acceleration(const TwoLinkParams& p, const Vec2& q, const Vec2& qd, const Vec2& tau,
                  double force_y) {
  const Vec2 rhs = tau + payload_torque(p, q, force_y) - coriolis(p, q, qd) * qd -
                   friction(p, qd) - gravity(p, q);
  return Eigen::LLT<Mat2>(inertia(p, q)).solve(rhs);  // B(q) is SPD for Table 5.1 (tested)
}

double energy(const TwoLinkParams& p, const Vec2& q, const Vec2& qd) {
  return 0.5 * qd.dot(inertia(p, q) * qd) + p.g1 * std::sin(q(0)) + p.g2 * std::sin(q(0) + q(1));
}

Vec2 forward_kinematics(const TwoLinkParams& p, const Vec2& q) {
  return {p.d1 * std::cos(q(0)) + p.d2 * std::cos(q(0) + q(1)),
          p.d1 * std::sin(q(0)) + p.d2 * std::sin(q(0) + q(1))};
}

std::optional<Vec2> inverse_kinematics(const TwoLinkParams& p, const Vec2& xy, bool q2_positive) {
  const double c2 = (xy.squaredNorm() - p.d1 * p.d1 - p.d2 * p.d2) / (2.0 * p.d1 * p.d2);
  if (!(c2 >= -1.0 && c2 <= 1.0)) return std::nullopt;
  const double q2 = q2_positive ? std::acos(c2) : -std::acos(c2);
  const double q1 =
      std::atan2(xy(1), xy(0)) - std::atan2(p.d2 * std::sin(q2), p.d1 + p.d2 * std::cos(q2));
  return Vec2(std::remainder(q1, 2.0 * std::numbers::pi), q2);   // q1 in [-pi, pi] like Tables 5.2, 5.4
}

}  // namespace smcv::plants
