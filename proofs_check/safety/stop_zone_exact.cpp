// The only translation unit that includes CGAL's Boolean set operations (compile cost).
#include "proofs_check/safety/stop_zone_exact.hpp"

#include <cmath>
#include <limits>
#include <list>
#include <numbers>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>

#include "controllers/safety/safety_geometry.hpp"

namespace smcv::proofs_check {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using KPoint = Kernel::Point_2;
using Traits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using PolygonSet = CGAL::General_polygon_set_2<Traits>;
using Polygon = Traits::General_polygon_2;
using PolygonWithHoles = Traits::General_polygon_with_holes_2;
using XCurve = Traits::X_monotone_curve_2;
using TPoint = Traits::Point_2;
using CoordNT = TPoint::CoordNT;

// The disk of radius b around c as a polygon of two x-monotone arcs (S1, S3, S5).
Polygon disk(const KPoint& c, const FT& b) {
  Traits traits;
  std::list<boost::variant<TPoint, XCurve>> parts;
  traits.make_x_monotone_2_object()(Traits::Curve_2(Kernel::Circle_2(c, b * b)), std::back_inserter(parts));
  Polygon pgn;
  for (const auto& part : parts) pgn.push_back(boost::get<XCurve>(part));
  return pgn;
}

// The rectangle from a to tip, half-width b along the normal (nx, ny) = (-sin, cos) of the link
// (S2 (5.201)-(5.203), S4 (5.205)-(5.207)), counterclockwise. (cos, sin) are doubles, so the
// normal's length differs from 1 by an ulp: the half-width is b to within 1e-16 relative.
Polygon rectangle(const KPoint& a, const KPoint& tip, const FT& nx, const FT& ny, const FT& b) {
  const Kernel::Vector_2 n(nx * b, ny * b);
  const KPoint p1 = a - n, p2 = tip - n, p3 = tip + n, p4 = a + n;
  Polygon pgn;
  pgn.push_back(XCurve(p1, p2));
  pgn.push_back(XCurve(p2, p3));
  pgn.push_back(XCurve(p3, p4));
  pgn.push_back(XCurve(p4, p1));
  return pgn;
}

// Elbow and end effector, exact from the doubles cos q1, sin q1, cos(q1+q2), sin(q1+q2).
struct ExactLinks {
  FT c1, s1, c12, s12;
  KPoint elbow, tip;
};
ExactLinks exact_links(double d1, double d2, const core::Vec2& q) {
  ExactLinks l{std::cos(q(0)), std::sin(q(0)), std::cos(q(0) + q(1)), std::sin(q(0) + q(1)), {}, {}};
  l.elbow = KPoint(FT(d1) * l.c1, FT(d1) * l.s1);                               // (5.212), alpha1 = d1
  l.tip = KPoint(l.elbow.x() + FT(d2) * l.c12, l.elbow.y() + FT(d2) * l.s12);   // (5.214), alpha2 = d2
  return l;
}

FT squared_distance_to_robot(const ExactLinks& l, const core::Vec2& p) {
  const KPoint x(p(0), p(1));
  return CGAL::min(CGAL::squared_distance(x, Kernel::Segment_2(KPoint(0, 0), l.elbow)),
                   CGAL::squared_distance(x, Kernel::Segment_2(l.elbow, l.tip)));
}

core::Vec2 approx(const TPoint& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

// Points along one boundary curve, source to target, `n` intervals.
template <class F>
void sample(const XCurve& cv, int n, F&& visit) {
  const core::Vec2 s = approx(cv.source()), t = approx(cv.target());
  if (cv.is_linear()) {
    for (int k = 0; k <= n; ++k) visit(s + (t - s) * (static_cast<double>(k) / n));
    return;
  }
  const auto circ = cv.supporting_circle();
  const core::Vec2 c(CGAL::to_double(circ.center().x()), CGAL::to_double(circ.center().y()));
  const double r = std::sqrt(CGAL::to_double(circ.squared_radius()));
  const double a0 = std::atan2(s(1) - c(1), s(0) - c(0));
  double sweep = std::atan2(t(1) - c(1), t(0) - c(0)) - a0;
  const double two_pi = 2 * std::numbers::pi;
  if (cv.orientation() == CGAL::COUNTERCLOCKWISE) {
    while (sweep < 0) sweep += two_pi;
  } else {
    while (sweep > 0) sweep -= two_pi;
  }
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + sweep * k / n;
    visit(c + r * core::Vec2(std::cos(a), std::sin(a)));
  }
}

}  // namespace

struct ExactStopZone::Impl {
  double d1, d2, b;
  core::Vec2 q;
  PolygonSet set;
  std::list<PolygonWithHoles> parts;
};

ExactStopZone::ExactStopZone(double d1, double d2, double b, const core::Vec2& q)
    : impl_(std::make_unique<Impl>()) {
  impl_->d1 = d1, impl_->d2 = d2, impl_->b = b, impl_->q = q;
  const ExactLinks l = exact_links(d1, d2, q);
  const FT fb(b);
  const KPoint origin(0, 0);
  PolygonSet& s = impl_->set;
  s.join(disk(origin, fb));                                // S1 (5.200)
  s.join(rectangle(origin, l.elbow, -l.s1, l.c1, fb));     // S2 (5.201)-(5.203)
  s.join(disk(l.elbow, fb));                               // S3 (5.204)
  s.join(rectangle(l.elbow, l.tip, -l.s12, l.c12, fb));    // S4 (5.205)-(5.207)
  s.join(disk(l.tip, fb));                                 // S5 (5.208)-(5.210)
  s.polygons_with_holes(std::back_inserter(impl_->parts));
}

ExactStopZone::~ExactStopZone() = default;
ExactStopZone::ExactStopZone(ExactStopZone&&) noexcept = default;
ExactStopZone& ExactStopZone::operator=(ExactStopZone&&) noexcept = default;

bool ExactStopZone::contains(const core::Vec2& p) const {
  const TPoint pt{CoordNT(FT(p(0))), CoordNT(FT(p(1)))};
  return impl_->set.oriented_side(pt) != CGAL::ON_NEGATIVE_SIDE;
}

int ExactStopZone::components() const { return static_cast<int>(impl_->parts.size()); }

int ExactStopZone::holes() const {
  int n = 0;
  for (const auto& p : impl_->parts) n += static_cast<int>(p.number_of_holes());
  return n;
}

BoundaryCheck ExactStopZone::check_boundary(int samples_per_curve) const {
  const Impl& m = *impl_;
  const controllers::RobotLinks links = controllers::robot_links(m.d1, m.d2, m.q);
  BoundaryCheck c;
  c.b = m.b;
  // Sampled coordinates carry a few ulps of |p| <= d1 + d2 + b (to_double of the exact point or
  // centre, one cos/sin, one multiply-add); the distance adds as many again.
  c.tolerance = 32 * std::numeric_limits<double>::epsilon() * (m.d1 + m.d2 + m.b);
  c.min_distance = std::numeric_limits<double>::infinity();
  auto visit_polygon = [&](const Polygon& pgn) {
    for (auto it = pgn.curves_begin(); it != pgn.curves_end(); ++it) {
      ++c.curves;
      sample(*it, samples_per_curve, [&](const core::Vec2& p) {
        const double d = controllers::distance_to_robot(links, p);
        c.min_distance = std::min(c.min_distance, d);
        c.max_distance = std::max(c.max_distance, d);
        ++c.points;
      });
    }
  };
  for (const auto& part : m.parts) {
    visit_polygon(part.outer_boundary());
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) visit_polygon(*h);
  }
  return c;
}

std::vector<core::Vec2> ExactStopZone::outline(double max_step) const {
  std::vector<core::Vec2> out;
  if (impl_->parts.empty()) return out;
  const Polygon& pgn = impl_->parts.front().outer_boundary();
  for (auto it = pgn.curves_begin(); it != pgn.curves_end(); ++it) {
    const double len = (approx(it->source()) - approx(it->target())).norm() +
                       (it->is_circular() ? impl_->b : 0.0);
    const int n = std::max(1, static_cast<int>(std::ceil(len * 2 / max_step)));
    sample(*it, n, [&](const core::Vec2& p) { out.push_back(p); });
  }
  return out;
}

double exact_squared_distance_to_robot(double d1, double d2, const core::Vec2& q, const core::Vec2& p) {
  return CGAL::to_double(squared_distance_to_robot(exact_links(d1, d2, q), p));
}

bool exact_touches(double d1, double d2, const core::Vec2& q, const core::Vec2& p, double ro) {
  return squared_distance_to_robot(exact_links(d1, d2, q), p) <= FT(ro) * FT(ro);
}

}  // namespace smcv::proofs_check
