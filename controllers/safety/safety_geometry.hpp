#pragma once
// Geometry of the safety concept (Section 5.2.1) for the control loop: the robot set R
// (5.211)-(5.215) as two link segments, the obstacle O (5.194), the safety disk D (5.197), the stop
// zone S (5.199)-(5.210), and the speeds of robot points (5.251)-(5.264). What the loop evaluates
// every step (the nearest point of R, the distance (5.211), the point speeds) is written once for a
// generic scalar (double for a run, SIMD lanes for the batched safety kernel) on `Planar<T>` points;
// the Eigen functions below are its double instances.
//
// S is the union of the disks S1, S3, S5 around the joints and the end effector and the rectangles
// S2, S4 along the links; S1 u S2 u S3 is the set of points within b of link 1 and S3 u S4 u S5 that
// of link 2, so p is in S iff its distance to one of the two segments is <= b. The exact CGAL
// construction (proofs_check/stop_zone_exact.hpp) is the reference this path is tested against.
#include <algorithm>
#include <cmath>

#include "core/math.hpp"
#include "core/types.hpp"

namespace smcv::controllers {

// A point of the plane, for any scalar type.
template <class T>
struct Planar {
  T x, y;
};

// Parameter in [0, 1] of the point of segment [a, b] closest to p (0 for a degenerate segment).
template <class T>
T closest_parameter(const Planar<T>& p, const Planar<T>& a, const Planar<T>& b) {
  const T abx = b.x - a.x, aby = b.y - a.y;
  const T len2 = abx * abx + aby * aby;
  const T t = ((p.x - a.x) * abx + (p.y - a.y) * aby) / len2;
  const T clamped = core::select(t < T(0.0), T(0.0), core::select(T(1.0) < t, T(1.0), t));
  return core::select(len2 > T(0.0), clamped, T(0.0));
}
template <class T>
Planar<T> on_segment(const Planar<T>& a, const Planar<T>& b, const T& t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}
template <class T>
T squared_distance(const Planar<T>& a, const Planar<T>& p) {
  const T dx = a.x - p.x, dy = a.y - p.y;
  return dx * dx + dy * dy;
}

// The point of R = [0, elbow] u [elbow, tip] nearest p and its distance (5.211).
template <class T>
struct Nearest {
  Planar<T> point;
  T distance;
};
template <class T>
Nearest<T> nearest_on_links(const Planar<T>& elbow, const Planar<T>& tip, const Planar<T>& p) {
  const Planar<T> base{T(0.0), T(0.0)};
  const Planar<T> near1 = on_segment(base, elbow, closest_parameter(p, base, elbow));
  const Planar<T> near2 = on_segment(elbow, tip, closest_parameter(p, elbow, tip));
  const T dd1 = squared_distance(near1, p), dd2 = squared_distance(near2, p);
  const auto first = dd1 <= dd2;
  return {{core::select(first, near1.x, near2.x), core::select(first, near1.y, near2.y)},
          core::min(core::sqrt(dd1), core::sqrt(dd2))};
}

// Speed of the point alpha2 along link 2, the square root of (5.260), with cos q2 given.
template <class T>
T link2_point_speed(double d1, double alpha2, const T& cos_q2, const T& qd1, const T& qd2) {
  const T s = qd1 + qd2;
  const T v2 = T(d1 * d1) * qd1 * qd1 + T(alpha2 * alpha2) * s * s + T(2.0 * d1 * alpha2) * qd1 * s * cos_q2;
  return core::sqrt(core::max(v2, T(0.0)));
}

// max over R of the point speed (5.273), exactly: along link 1 it is alpha1 |q1'| (5.255), largest
// at the elbow; along link 2 (5.260) is a convex quadratic in alpha2, largest at an end.
template <class T>
T fastest_point_speed(double d1, double d2, const T& cos_q2, const T& qd1, const T& qd2) {
  return core::max(T(d1) * core::abs(qd1), link2_point_speed(d1, d2, cos_q2, qd1, qd2));
}

// The bound (5.264) / (5.274): max_j |q_j'| (d1 + 2 d2).
template <class T>
T point_speed_bound(double d1, double d2, const T& qd1, const T& qd2) {
  return core::max(core::abs(qd1), core::abs(qd2)) * T(d1 + 2.0 * d2);
}

inline Planar<double> planar(const core::Vec2& v) { return {v(0), v(1)}; }

// The two links of R for the configuration q: joint J1 at the origin, the elbow, the end effector.
struct RobotLinks {
  core::Vec2 elbow;
  core::Vec2 tip;
};

inline RobotLinks robot_links(double d1, double d2, const core::Vec2& q) {
  const core::Vec2 elbow(d1 * std::cos(q(0)), d1 * std::sin(q(0)));               // (5.212)
  return {elbow, elbow + core::Vec2(d2 * std::cos(q(0) + q(1)), d2 * std::sin(q(0) + q(1)))};  // (5.214)
}

// Distance from p to R (5.211).
inline double distance_to_robot(const RobotLinks& r, const core::Vec2& p) {
  return nearest_on_links(planar(r.elbow), planar(r.tip), planar(p)).distance;
}

// The point of R closest to p.
inline core::Vec2 nearest_robot_point(const RobotLinks& r, const core::Vec2& p) {
  const Planar<double> n = nearest_on_links(planar(r.elbow), planar(r.tip), planar(p)).point;
  return {n.x, n.y};
}

// p in S (5.199): within b of link 1 (S1 u S2 u S3) or of link 2 (S3 u S4 u S5). Closed set.
inline bool in_stop_zone(const RobotLinks& r, const core::Vec2& p, double b) {
  return distance_to_robot(r, p) <= b;
}

// p in D (5.197).
inline bool in_safety_disk(double d1, double d2, double b, const core::Vec2& p) {
  return p.norm() <= d1 + d2 + b;
}

// Some point of R lies in O (5.194): the obstacle of radius ro centred at p touches the robot.
inline bool touches(const RobotLinks& r, const core::Vec2& p, double ro) {
  return distance_to_robot(r, p) <= ro;
}

inline double link2_point_speed(double d1, double alpha2, double q2, const core::Vec2& qd) {
  return link2_point_speed(d1, alpha2, std::cos(q2), qd(0), qd(1));
}
inline double fastest_point_speed(double d1, double d2, const core::Vec2& q, const core::Vec2& qd) {
  return fastest_point_speed(d1, d2, std::cos(q(1)), qd(0), qd(1));
}
inline double point_speed_bound(double d1, double d2, const core::Vec2& qd) {
  return point_speed_bound(d1, d2, qd(0), qd(1));
}

// The fastest robot point inside O, or a negative value when O does not touch R. The points of a
// link inside a disk form one parameter interval; the speed is monotone (link 1) or convex (link 2)
// along the link, so the largest speed is at an end of that interval.
inline double fastest_contact_speed(double d1, double d2, const core::Vec2& q, const core::Vec2& qd,
                                    const core::Vec2& p, double ro) {
  const RobotLinks r = robot_links(d1, d2, q);
  double best = -1.0;
  // |a + t (b - a) - p|^2 <= ro^2 for t in [0, 1]: the roots of a quadratic in t.
  auto interval = [&](const core::Vec2& a, const core::Vec2& b, double& lo, double& hi) {
    const core::Vec2 u = b - a, w = a - p;
    const double A = u.squaredNorm(), B = 2.0 * u.dot(w), C = w.squaredNorm() - ro * ro;
    const double disc = B * B - 4.0 * A * C;
    if (A <= 0 || disc < 0) return false;
    const double sq = std::sqrt(disc);
    lo = std::max(0.0, (-B - sq) / (2.0 * A));
    hi = std::min(1.0, (-B + sq) / (2.0 * A));
    return lo <= hi;
  };
  double lo = 0, hi = 0;
  if (interval(core::Vec2::Zero(), r.elbow, lo, hi)) best = std::max(best, hi * d1 * std::abs(qd(0)));
  if (interval(r.elbow, r.tip, lo, hi))
    best = std::max({best, link2_point_speed(d1, lo * d2, q(1), qd),
                     link2_point_speed(d1, hi * d2, q(1), qd)});
  return best;
}

}  // namespace smcv::controllers
