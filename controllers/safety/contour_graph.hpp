#pragma once
// The circular contour graph (5.198) of the safety concept: the bound l_ci,j of the joint
// velocities as a function of the obstacle centre p_oc, and its time derivative (5.217)-(5.218).
#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/math.hpp"
#include "core/records.hpp"
#include "core/types.hpp"

namespace smcv::controllers {

// What a user sets of (5.198); the safety disk's radius d1 + d2 + b (5.197) follows from the robot
// and the stop zone (contour_graph()). No default is a thesis example (Section 5.2.2 uses 30 deg/s,
// 10 deg/s, 0.15).
struct ContourLimits {
  double l_high = 0;        // [rad/s]
  double l_low = 0;         // [rad/s]
  double m = 0;             // [rad/s per m]
};

// No default is a thesis example (Section 5.2.2: 2.75 m): a default-constructed graph fails check().
struct ContourGraph {
  double l_high = 0;        // [rad/s], the cap far from the robot
  double l_low = 0;         // [rad/s], inside the safety disk, 0 < l_low <= l_high
  double m = 0;             // slope of phi in |p_oc| [rad/s per m], > 0 (5.198)
  double disk_radius = 0;   // d1 + d2 + b, the radius of the safety disk D (5.197), > 0

  // Generic in the scalar (core/math.hpp), on p_oc = (x, y) and its velocity: double, SIMD lanes.
  // phi of (5.198), at the distance r = |p_oc|.
  template <class T>
  T phi(const T& r) const { return T(l_low) + T(m) * (r - T(disk_radius)); }
  // l_ci,j (5.198): l_low inside D, phi outside, capped at l_high.
  template <class T>
  T value(const T& x, const T& y) const {
    const T r = core::sqrt(x * x + y * y);
    return core::select(r <= T(disk_radius), T(l_low), core::min(phi(r), T(l_high)));
  }
  // d l_ci,j / dt (5.217)-(5.218): m (p . p') / |p| on the sloped part outside D, else 0.
  template <class T>
  T rate(const T& x, const T& y, const T& vx, const T& vy) const {
    const T r = core::sqrt(x * x + y * y);
    return core::select((r > T(disk_radius)) & (phi(r) <= T(l_high)), T(m) * (x * vx + y * vy) / r, T(0.0));
  }
  double value(const core::Vec2& p) const { return value(p(0), p(1)); }
  double rate(const core::Vec2& p, const core::Vec2& p_dot) const { return rate(p(0), p(1), p_dot(0), p_dot(1)); }
};

// The graph of a robot with links d1, d2 and a stop zone of size b: disk radius d1 + d2 + b (5.197).
inline ContourGraph contour_graph(const ContourLimits& c, double d1, double d2, double b) {
  return {c.l_high, c.l_low, c.m, d1 + d2 + b};
}

// 0 < l_low <= l_high, m > 0, disk_radius > 0, all finite (5.197)-(5.198).
inline std::vector<core::Hypothesis> check(const ContourGraph& g) {
  const bool finite = std::isfinite(g.l_high) && std::isfinite(g.l_low) && std::isfinite(g.m) &&
                      std::isfinite(g.disk_radius);
  return {{"contour graph finite", "(5.198)", finite,
           fmt::format("l_high = {}, l_low = {}, m = {}, disk_radius = {}, must be finite", g.l_high, g.l_low, g.m,
                       g.disk_radius)},
          {"l_low > 0", "(5.198)", g.l_low > 0, fmt::format("l_low = {} rad/s, must be > 0", g.l_low)},
          {"l_low <= l_high", "(5.198)", g.l_low <= g.l_high,
           fmt::format("l_high = {} rad/s, must be >= l_low = {} rad/s", g.l_high, g.l_low)},
          {"m > 0", "(5.198)", g.m > 0, fmt::format("m = {}, must be > 0", g.m)},
          {"disk_radius > 0", "(5.197)", g.disk_radius > 0, fmt::format("disk_radius = {} m, must be > 0", g.disk_radius)}};
}

}  // namespace smcv::controllers
