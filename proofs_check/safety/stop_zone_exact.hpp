#pragma once
// The stop zone S (5.199)-(5.210) built exactly with CGAL: the Boolean union of the disks S1, S3,
// S5 and the rectangles S2, S4 (General_polygon_set_2 over Gps_circle_segment_traits_2 on an exact
// kernel). The link directions (cos, sin) are the doubles the control loop uses; from there every
// coordinate, corner and membership decision is exact. CGAL stays inside stop_zone_exact.cpp.
#include <memory>
#include <vector>

#include "core/types.hpp"

namespace smcv::proofs_check {

// The thesis's claim for S (Fig. 5.10): every point of its boundary is at distance >= b from R.
// Checked on points sampled along every boundary curve of the CGAL union (segments and arcs).
struct BoundaryCheck {
  double b = 0;              // the stop-zone size
  int curves = 0;            // x-monotone curves on the boundary of S
  int points = 0;            // points checked
  double min_distance = 0;   // min over the points of the distance to R [m]
  double max_distance = 0;   // max; S = R + disk(b), so every boundary point is at exactly b
  double tolerance = 0;      // rounding of the sampled points' double coordinates [m]
  bool holds() const { return min_distance >= b - tolerance; }          // the thesis's claim
  bool tight() const { return max_distance <= b + tolerance; }          // S is no larger
};

class ExactStopZone {
 public:
  ExactStopZone(double d1, double d2, double b, const core::Vec2& q);
  ~ExactStopZone();
  ExactStopZone(ExactStopZone&&) noexcept;
  ExactStopZone& operator=(ExactStopZone&&) noexcept;

  // p in S, boundary included, decided exactly for the double point p.
  bool contains(const core::Vec2& p) const;

  // The union's structure: connected components and holes (both 1 and 0 when S is star-shaped).
  int components() const;
  int holes() const;

  BoundaryCheck check_boundary(int samples_per_curve) const;

  // The outer boundary as a closed polyline (for figures), arcs sampled every `max_step` m.
  std::vector<core::Vec2> outline(double max_step) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Squared distance from p to R (5.211), exact (CGAL's exact kernel on the double inputs), and
// whether O of radius ro centred at p touches R, decided exactly.
double exact_squared_distance_to_robot(double d1, double d2, const core::Vec2& q, const core::Vec2& p);
bool exact_touches(double d1, double d2, const core::Vec2& q, const core::Vec2& p, double ro);

}  // namespace smcv::proofs_check
