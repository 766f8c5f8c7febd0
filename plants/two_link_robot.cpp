#include "plants/two_link_robot.hpp"

#include <cmath>
#include <numbers>

#include "core/math.hpp"

namespace smcv::plants {

using core::Mat2;
using core::Vec2;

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
