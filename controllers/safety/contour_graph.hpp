#pragma once
// The circular contour graph (5.198) of the safety concept: the bound l_ci,j of the joint
// velocities as a function of the obstacle centre p_oc, and its time derivative (5.217)-(5.218).
#include <algorithm>

#include "core/types.hpp"

namespace smcv::controllers {

struct ContourGraph {
  double l_high = 0.5235987755982988;   // 30 deg/s [rad/s], Section 5.2.2
  double l_low = 0.17453292519943295;   // 10 deg/s [rad/s]
  double m = 0.15;                      // slope of phi in |p_oc| [rad/s per m], (5.198)
  double disk_radius = 2.75;            // d1 + d2 + b, the radius of the safety disk D (5.197)

  // phi of (5.198).
  double phi(const core::Vec2& p) const { return l_low + m * (p.norm() - disk_radius); }
  // l_ci,j (5.198): l_low inside D, phi outside, capped at l_high.
  double value(const core::Vec2& p) const {
    return p.norm() <= disk_radius ? l_low : std::min(phi(p), l_high);
  }
  // d l_ci,j / dt (5.217)-(5.218): m (p . p') / |p| on the sloped part outside D, else 0.
  double rate(const core::Vec2& p, const core::Vec2& p_dot) const {
    const double r = p.norm();
    return r > disk_radius && phi(p) <= l_high ? m * p.dot(p_dot) / r : 0.0;
  }
};

}  // namespace smcv::controllers
