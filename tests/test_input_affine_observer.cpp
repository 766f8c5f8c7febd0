// The differentiator as the observer of an input-affine plant of relative degree n (2.189)-(2.193): Phi, its
// Jacobian and the companion terms against hand formulas, y^(n+1) against central differences along a run,
// the interval enclosures against points, Newton's inverse, the step's allocations, and the seeded campaign
// with its two broken variants.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_observers/input_affine_check.hpp"
#include "core/random.hpp"
#include "estimators/sliding_observers/input_affine_observer.hpp"
#include "non_vacuity.hpp"
#include "sample_size.hpp"
#include "numerics/interval.hpp"
#include "plants/lie_coordinates.hpp"

using namespace smcv;
using numerics::Interval;

namespace {

constexpr unsigned long long kSeed = 2118;

// p = (k1, k2, gamma, delta, beta) of the n = 2 chain.
const std::array<double, 5> kP2{2.0, 3.0, 0.2, 0.4, 0.5};
const std::array<double, 6> kP3{6.0, 11.0, 6.0, 0.1, 0.3, 0.4};   // (s + 1)(s + 2)(s + 3)

}  // namespace

// Checks (2.191), (2.197) and (2.192) for n = 2 against their hand forms: h = x1 + beta sin x1, zeta2 = h'(x1) x2,
// a = h''(x1) x2^2 + h'(x1) f2, b = h'(x1) (1 + delta cos x1), L_g h = 0.
TEST(LieCoordinates, PhiItsJacobianAndTheCompanionTermsMatchTheHandFormsForNTwo) {
  const analysis::OutputChain<2> plant;
  const std::array<double, 2> x{0.7, -1.3};
  const double k1 = kP2[0], k2 = kP2[1], gamma = kP2[2], delta = kP2[3], beta = kP2[4];
  const double h1 = 1 + beta * std::cos(x[0]), h2 = -beta * std::sin(x[0]);
  const double f2 = -k1 * x[0] - k2 * x[1] - gamma * std::sin(x[0]);
  const auto zeta = plants::lie_coordinates<2>(plant, x, kP2);
  EXPECT_NEAR(zeta[0], x[0] + beta * std::sin(x[0]), 1e-15);
  EXPECT_NEAR(zeta[1], h1 * x[1], 1e-15);
  const auto J = plants::lie_jacobian<2>(plant, x, kP2);
  EXPECT_NEAR(J[0][0], h1, 1e-15);
  EXPECT_NEAR(J[0][1], 0.0, 1e-15);
  EXPECT_NEAR(J[1][0], h2 * x[1], 1e-15);
  EXPECT_NEAR(J[1][1], h1, 1e-15);
  const auto terms = plants::companion_terms<2>(plant, x, kP2);
  EXPECT_NEAR(terms.a, h2 * x[1] * x[1] + h1 * f2, 1e-14);
  EXPECT_NEAR(terms.b, h1 * (1 + delta * std::cos(x[0])), 1e-15);
  const auto gains = plants::input_gains<2>(plant, x, kP2);
  EXPECT_EQ(gains[0], 0.0);
  EXPECT_EQ(gains[1], terms.b);
}

// Checks y^(n+1) (plants::output_rate) for n = 3 against central differences of a + b u along an RK4 run (a second
// formulation: the rate from the trajectory, not from the Lie derivatives), and the interval enclosures of Phi and
// of y^(n+1) over a box against the values at points inside it.
TEST(LieCoordinates, TheOutputRateMatchesDifferencesAlongARunAndTheEnclosuresHoldThePoints) {
  const analysis::OutputChain<3> plant;
  const double a = 0.8, w = 1.3;
  auto field = [&](const std::array<double, 3>& y, double t) {
    const auto f = plant.f(y, kP3), g = plant.g(y, kP3);
    std::array<double, 3> d;
    for (int i = 0; i < 3; ++i) d[i] = f[i] + g[i] * a * std::sin(w * t);
    return d;
  };
  auto rk4 = [&](std::array<double, 3> x, double t, double dt) {
    auto ax = [](std::array<double, 3> y, double s, const std::array<double, 3>& k) {
      for (int i = 0; i < 3; ++i) y[i] += s * k[i];
      return y;
    };
    const auto k1 = field(x, t), k2 = field(ax(x, dt / 2, k1), t + dt / 2), k3 = field(ax(x, dt / 2, k2), t + dt / 2),
               k4 = field(ax(x, dt, k3), t + dt);
    for (int i = 0; i < 3; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    return x;
  };
  auto q = [&](const std::array<double, 3>& x, double t) {
    const auto c = plants::companion_terms<3>(plant, x, kP3);
    return c.a + c.b * a * std::sin(w * t);
  };
  std::array<double, 3> x{0.5, -0.4, 0.9};
  const double dt = 1e-4;
  double t = 0, worst = 0;
  for (int k = 1; k <= 20000; ++k) {
    const auto next = rk4(x, t, dt);
    if (k % 4000 == 0) {
      const auto before = rk4(x, t, -dt);   // x(t - dt) by the same rule backwards
      const double fd = (q(next, t + dt) - q(before, t - dt)) / (2 * dt);
      const double exact = plants::output_rate<3>(plant, x, kP3, a * std::sin(w * t), a * w * std::cos(w * t));
      worst = std::max(worst, std::abs(fd - exact) / (1 + std::abs(exact)));
    }
    x = next, t += dt;
  }
  std::printf("y^(4) against central differences: worst relative %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(worst, 0.0);

  core::Rng rng = core::make_rng(kSeed, 1);
  std::array<Interval, 6> P;
  for (int i = 0; i < 6; ++i) P[i] = Interval(kP3[i]);
  const std::array<Interval, 3> X{Interval(-0.5, 0.3), Interval(0.1, 0.6), Interval(-1.0, -0.2)};
  const Interval U(-0.4, 0.4), Ud(-0.2, 0.5);
  const auto Z = plants::lie_coordinates<3>(plant, X, P);
  const Interval R = plants::output_rate<3>(plant, X, P, U, Ud);
  for (int s = 0; s < 200; ++s) {
    std::array<double, 3> xs;
    for (int i = 0; i < 3; ++i) xs[i] = core::uniform(rng, X[i].lower(), X[i].upper());
    const double us = core::uniform(rng, U.lower(), U.upper()), uds = core::uniform(rng, Ud.lower(), Ud.upper());
    const auto z = plants::lie_coordinates<3>(plant, xs, kP3);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(boost::numeric::in(z[i], Z[i])) << i;
    EXPECT_TRUE(boost::numeric::in(plants::output_rate<3>(plant, xs, kP3, us, uds), R));
  }
}

// Checks Newton's inverse of Phi: Phi^-1(Phi(x)) = x from a start far from x, for n = 3, and that the observer's
// step allocates nothing.
TEST(InputAffineObserver, NewtonInvertsPhiAndTheStepDoesNotAllocate) {
  const analysis::OutputChain<3> plant;
  core::Rng rng = core::make_rng(kSeed, 2);
  for (int s = 0; s < 50; ++s) {
    std::array<double, 3> x;
    for (auto& v : x) v = core::uniform(rng, -3, 3);
    const auto zeta = plants::lie_coordinates<3>(plant, x, kP3);
    std::array<double, 3> back{0, 0, 0};
    ASSERT_TRUE((estimators::invert_lie_coordinates<3>(plant, kP3, zeta, back)));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], x[i], 1e-10 * (1 + std::abs(x[i])));
  }
  estimators::InputAffineObserver<3, analysis::OutputChain<3>, std::array<double, 6>> obs(plant, kP3, 50);
  obs.reset(0.1, {0, 0, 0});
  const smcv_test::AllocationCounter counter;
  double y = 0.1;
  for (int k = 0; k < 1000; ++k) y = 0.1 + 0.2 * std::sin(1e-3 * k), obs.step(y, 1e-3);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_THROW((estimators::InputAffineObserver<3, analysis::OutputChain<3>, std::array<double, 6>>(plant, kP3, -1)),
               std::exception);
}

// Checks the campaign: on seeded chains of n = 2 and 3 with y = x1 + beta sin x1, x^ = Phi^-1(z) converges with order
// 2 in tau and every z_i with n + 1 - i; L a thousandth of the certified bound, and x^ = z without Phi^-1 (the companion
// reading (2.183)), are both caught.
TEST(InputAffineObserver, TheCampaignHoldsAndAnUndersizedLOrAMissingInverseIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const int runs = smcv_test::sample(4);   // n = 2 and 3 alternate: both under the sanitizers too
  const auto good = analysis::check_input_affine_observer(kSeed, runs, analysis::InputAffineVariant::faithful);
  std::printf("%d of %d off, worst %.3f; %s\n", good.violations, good.runs, good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.runs, runs);
  EXPECT_EQ(good.violations, 0);
  const auto small = analysis::check_input_affine_observer(kSeed, runs, analysis::InputAffineVariant::small_L);
  std::printf("L x 0.001: %d of %d off; %s\n", small.violations, small.runs, small.note.c_str());
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.165, "the fitted orders of x^ and z");
    EXPECT_GT(small.violations, 0);
  }
  const auto plain = analysis::check_input_affine_observer(kSeed, runs, analysis::InputAffineVariant::without_inverse);
  std::printf("no inverse: %d of %d off; %s\n", plain.violations, plain.runs, plain.note.c_str());
  EXPECT_EQ(plain.violations, plain.runs);
}
