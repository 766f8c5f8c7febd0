// Section 2.1.2 on seeded MIMO plants sigma' = a + B u with a = A0 sigma + d(t), |d_i| <= a_M,i and
// B = (I + Delta) B~, |Delta_ij| < D_ij: every channel reaches zero within (2.84), the gains are
// non-negative (Frobenius-Perron), and gains that ignore the coupling (D's off-diagonal) are caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "non_vacuity.hpp"
#include "sample_size.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2113;


}  // namespace

// Checks the MIMO relay (2.79), (2.90)-(2.91) under (2.85)-(2.87) and its reachability condition (2.82).
TEST(MimoRelay, EveryChannelReachesWithin284AndGainsIgnoringTheCouplingAreCaught) {
  std::printf("seed %llu\n", kSeed);
  const int runs = smcv_test::sample(20);
  const auto good = analysis::check_mimo_relay(kSeed, runs, false);
  std::printf("MIMO relay: %d channels, %d late, worst t_r / (2.84) %.3f; %s\n", good.runs, good.violations,
              good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.violations, 0);
  EXPECT_EQ(good.note, "gains non-negative in every step (Frobenius-Perron)");
  const auto broken = analysis::check_mimo_relay(kSeed, runs, true);   // the controller's D without its off-diagonal
  std::printf("gains from D's diagonal only: %d of %d channels late\n", broken.violations, broken.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.591, "(2.84) reaching time");
    EXPECT_GT(broken.violations, 0);
  }
}

TEST(MimoRelay, RejectsADWithoutANonNegativeSolutionAndStepsDoNotAllocate) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  const VectorXd one = VectorXd::Ones(2);
  EXPECT_THROW(controllers::MimoRelaySmc({I2, (MatrixXd(2, 2) << 0.5, 0.7, 0.7, 0.5).finished(), one, one}),
               core::InvalidParameter);   // spectral radius 1.2 (2.88)
  EXPECT_THROW(controllers::MimoRelaySmc({I2, (MatrixXd(2, 2) << 0.1, -0.2, 0.1, 0.1).finished(), one, one}),
               core::InvalidParameter);   // a negative D_ij
  EXPECT_THROW(controllers::MimoRelaySmc({MatrixXd::Zero(2, 2), 0.1 * I2, one, one}), core::InvalidParameter);
  controllers::MimoRelaySmc c({I2, 0.2 * MatrixXd::Ones(2, 2), one, one, numerics::Discretization::explicit_euler, 0});
  const VectorXd s = (VectorXd(2) << 0.3, -0.1).finished(), a = (VectorXd(2) << 1, 2).finished(), r = VectorXd::Zero(2);
  const smcv_test::AllocationCounter news;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += c.step(s, a, r)(0);
  EXPECT_EQ(news.count(), 0);
  // (I - D) k = z by hand: z = a_M + D |a| + mu / sqrt2 = 1 + 0.6 + 0.7071 per row, k = z / (1 - 0.4).
  EXPECT_NEAR(c.gains()(0), (1 + 0.2 * 3 + 1 / std::sqrt(2.0)) / 0.6, 1e-12);
  EXPECT_TRUE(std::isfinite(sum));
}

// (2.84) by hand: |sigma(0)| sqrt2 / mu = 0.3 sqrt2 / 0.6 = 0.70710678 s, odd in sigma(0).
TEST(MimoRelay, ReachingTimeBoundByHand) {
  EXPECT_NEAR(controllers::relay_reaching_time_bound(0.3, 0.6), 0.70710678, 1e-8);
  EXPECT_NEAR(controllers::relay_reaching_time_bound(-0.3, 0.6), 0.70710678, 1e-8);
}

// Checks the non-input-affine case (2.98)-(2.104): the relay on the augmented state (x, u) with v = u' reaches
// sigma = 0 within |sigma(t0)| / eta on seeded plants x' = -a x + b (u + c sin u) + d(t) (the bound is conservative:
// Psi_M bounds the whole box); a gain a twentieth of (2.104)'s is caught.
TEST(MimoRelay, NonInputAffinePlantReachesThroughTheAugmentedStateAndAWeakGainIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_non_affine(kSeed, 12, 1.0);
  std::printf("non-affine: %d runs, %d late, worst %.3f; %s\n", good.runs, good.violations, good.worst_ratio, good.note.c_str());
  EXPECT_GE(good.runs, 10);
  EXPECT_EQ(good.violations, 0);
  smcv_test::expect_not_vacuous(good.worst_ratio, 0.156, "the augmented relay's reaching time");
  const auto broken = analysis::check_non_affine(kSeed, 12, 0.05);
  std::printf("k x 0.05: %d of %d late; %s\n", broken.violations, broken.runs, broken.note.c_str());
  EXPECT_GT(broken.violations, 0);
}

