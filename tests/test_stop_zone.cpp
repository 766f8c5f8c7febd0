// The stop zone S (5.199)-(5.210): the exact CGAL union against the double fast path of the control
// loop, and the thesis's claim (Fig. 5.10) that every boundary point of S is at distance >= b from R.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/safety/safety_geometry.hpp"
#include "core/random.hpp"
#include "proofs_check/safety/stop_zone_exact.hpp"
#include "sample_size.hpp"

using namespace smcv;
using controllers::RobotLinks;
using core::Vec2;

namespace {
constexpr double kD1 = 0.6, kD2 = 0.4;   // Table 5.1
constexpr unsigned long long kSeed = 20261213;
}  // namespace

TEST(StopZone, ExactAndFastAgreeOnRandomConfigurationsAndPoints) {
  // 200 configurations x 60 points (12 000; under the sanitizers the first 50, sample_size.hpp): uniform points in the safety disk's bounding box and
  // points placed at distance b (1 +- 1e-9) from R along the normal of a random robot point, where
  // a wrong construction (a missing figure, a rectangle of width b instead of 2b) would disagree.
  std::printf("seed %llu\n", kSeed);
  int compared = 0, near_boundary = 0;
  const int configurations = smcv_test::sample(200);
  for (int c = 0; c < configurations; ++c) {
    core::Rng rng = core::make_rng(kSeed, c);
    const double b = core::uniform(rng, 0.05, 2.0);
    const Vec2 q(core::uniform(rng, -std::numbers::pi, std::numbers::pi),
                 core::uniform(rng, -std::numbers::pi, std::numbers::pi));
    const proofs_check::ExactStopZone exact(kD1, kD2, b, q);
    const RobotLinks r = controllers::robot_links(kD1, kD2, q);
    const double reach = kD1 + kD2 + b;
    for (int k = 0; k < 60; ++k) {
      Vec2 p;
      if (k < 30) {
        p = Vec2(core::uniform(rng, -reach, reach), core::uniform(rng, -reach, reach));
      } else {
        // A random direction from a random robot point; step until the distance to R is b.
        const double t = core::uniform(rng, 0, 1);
        const Vec2 base = k % 2 ? Vec2(t * r.elbow) : Vec2(r.elbow + t * (r.tip - r.elbow));
        const double a = core::uniform(rng, -std::numbers::pi, std::numbers::pi);
        const Vec2 dir(std::cos(a), std::sin(a));
        double lo = 0, hi = 2 * reach + b;   // bisection on s -> distance(base + s dir) - b
        for (int it = 0; it < 200; ++it) {
          const double mid = 0.5 * (lo + hi);
          (controllers::distance_to_robot(r, base + mid * dir) < b ? lo : hi) = mid;
        }
        const Vec2 on = base + lo * dir;
        const Vec2 nearest = controllers::nearest_robot_point(r, on);
        const Vec2 normal = (on - nearest).normalized();
        p = nearest + normal * b * (k % 4 < 2 ? 1 - 1e-9 : 1 + 1e-9);
        ++near_boundary;
      }
      const bool fast = controllers::in_stop_zone(r, p, b);
      ASSERT_EQ(exact.contains(p), fast) << "config " << c << " q = (" << q(0) << ", " << q(1)
                                         << ") b = " << b << " p = (" << p(0) << ", " << p(1)
                                         << ") distance to R " << controllers::distance_to_robot(r, p);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 60 * configurations);
  EXPECT_EQ(near_boundary, 30 * configurations);
}

TEST(StopZone, ExactBoundaryPointsAreInside) {
  // q = (0, 0): every coordinate is exact, so points exactly on the boundary are decidable: S is
  // closed, both paths must say inside; a step of one ulp outward must say outside.
  const double b = 0.5;
  const proofs_check::ExactStopZone exact(kD1, kD2, b, Vec2(0, 0));
  const RobotLinks r = controllers::robot_links(kD1, kD2, Vec2(0, 0));
  for (const Vec2& p : {Vec2(0.3, b), Vec2(0.8, -b), Vec2(-b, 0), Vec2(kD1 + kD2 + b, 0), Vec2(0, -b)}) {
    EXPECT_TRUE(exact.contains(p)) << p.transpose();
    EXPECT_TRUE(controllers::in_stop_zone(r, p, b)) << p.transpose();
  }
  const Vec2 outside(std::nextafter(kD1 + kD2 + b, 10.0), 0);
  EXPECT_FALSE(exact.contains(outside));
  EXPECT_FALSE(controllers::in_stop_zone(r, outside, b));
  EXPECT_FALSE(exact.contains(Vec2(0.3, std::nextafter(b, 1.0))));
}

TEST(StopZone, BoundaryIsAtDistanceBFromTheRobot) {
  // Fig. 5.10: every point of the boundary of S is at distance >= b from R; and since S is the
  // Minkowski sum of R with the disk of radius b, at distance exactly b. 100 random configurations (25
  // under the sanitizers), the stretched arm, and the folded arm (q2 = +-pi) where the links overlap.
  std::printf("seed %llu\n", kSeed);
  std::vector<Vec2> configs = {Vec2(0, 0), Vec2(0.3, std::numbers::pi), Vec2(-1, -std::numbers::pi)};
  core::Rng rng = core::make_rng(kSeed, 999);
  for (int k = 0; k < smcv_test::sample(100); ++k)
    configs.emplace_back(core::uniform(rng, -4, 4), core::uniform(rng, -4, 4));
  double worst = 0;
  for (const Vec2& q : configs) {
    const double b = q(0) == 0 ? 1.75 : 0.2 + std::abs(std::fmod(q(0) * 7.0, 1.5));
    const proofs_check::ExactStopZone exact(kD1, kD2, b, q);
    EXPECT_EQ(exact.components(), 1);
    EXPECT_EQ(exact.holes(), 0);   // the union of two stadia through the elbow is star-shaped
    const auto check = exact.check_boundary(16);
    EXPECT_GT(check.points, 50);
    EXPECT_TRUE(check.holds()) << "q = " << q.transpose() << " b = " << b << " min distance "
                               << check.min_distance << " tolerance " << check.tolerance;
    EXPECT_TRUE(check.tight()) << "q = " << q.transpose() << " max distance " << check.max_distance;
    worst = std::max({worst, b - check.min_distance, check.max_distance - b});
  }
  std::printf("largest |distance - b| on the boundary: %.3g m\n", worst);
}

TEST(StopZone, UndersizedZoneFailsTheBoundaryCheck) {
  // Teeth: a zone built with size 1.0 does not satisfy the claim for b = 1.2.
  const proofs_check::ExactStopZone small(kD1, kD2, 1.0, Vec2(0.4, -0.7));
  auto check = small.check_boundary(16);
  check.b = 1.2;
  EXPECT_FALSE(check.holds());
}

TEST(StopZone, ExactDistanceAndContactAgreeWithTheFastPath) {
  std::printf("seed %llu\n", kSeed);
  core::Rng rng = core::make_rng(kSeed, 4242);
  int touching = 0;
  for (int k = 0; k < 10000; ++k) {
    const Vec2 q(core::uniform(rng, -4, 4), core::uniform(rng, -4, 4));
    const Vec2 p(core::uniform(rng, -2, 2), core::uniform(rng, -2, 2));
    const double ro = 0.5;
    const RobotLinks r = controllers::robot_links(kD1, kD2, q);
    const double d = controllers::distance_to_robot(r, p);
    const double exact2 = proofs_check::exact_squared_distance_to_robot(kD1, kD2, q, p);
    ASSERT_NEAR(std::sqrt(exact2), d, 1e-14);
    if (std::abs(d - ro) > 1e-12) {
      ASSERT_EQ(proofs_check::exact_touches(kD1, kD2, q, p, ro), d <= ro);
    }
    touching += d <= ro;
  }
  EXPECT_GT(touching, 1000);   // both outcomes are exercised
  EXPECT_LT(touching, 9000);
}
