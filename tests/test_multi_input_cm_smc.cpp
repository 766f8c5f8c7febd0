// Algorithm 1 with m inputs (4.59)-(4.64): each channel is Algorithm 1 on its own sliding variable, and Theorem 6's
// return time and gain peak hold per channel on seeded random systems; a sign slip between channels is caught.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/adaptive_smc/cm_smc.hpp"
#include "core/errors.hpp"
#include "non_vacuity.hpp"

using namespace smcv;

namespace {
constexpr unsigned long long kSeed = 2118;
}

// Checks (4.64) per channel: the multi-input controller's u_i equals a single-channel Algorithm 1 fed sigma_i alone.
TEST(MultiInputCmSmc, EachChannelIsAlgorithm1OnItsOwnSlidingVariable) {
  const std::vector<controllers::CmSmcParams> p{{0.1, 1, 10, 20, 1, 8}, {0.3, 2, 5, 10, 1.5, 4}};
  controllers::MultiInputCmSmc both(p);
  controllers::CmSmc first(p[0]), second(p[1]);
  Eigen::VectorXd sigma(2), u_star(2), sign(2);
  sign << 1, -1;
  for (int k = 0; k < 400; ++k) {
    sigma << 0.5 * std::sin(0.05 * k), 0.8 * std::cos(0.03 * k);
    u_star << 0.2 * std::cos(0.1 * k), -0.4;
    const Eigen::VectorXd u = both.step(sigma, u_star, sign, 1e-3);
    EXPECT_DOUBLE_EQ(u(0), first.step(sigma(0), u_star(0), 1, 1e-3)) << k;
    EXPECT_DOUBLE_EQ(u(1), second.step(sigma(1), u_star(1), -1, 1e-3)) << k;
    EXPECT_DOUBLE_EQ(both.channel(1).gain(), second.gain());
  }
  const smcv_test::AllocationCounter news;
  both.step(sigma, u_star, sign, 1e-3);
  EXPECT_EQ(news.count(), 0);
  EXPECT_THROW(controllers::MultiInputCmSmc({}), core::InvalidParameter);
  EXPECT_THROW(controllers::MultiInputCmSmc({{0.1, 1, 10, 20, 1, 8}, {0, 1, 10, 20, 1, 8}}), core::InvalidParameter);   // psi = 0
}

// Checks Theorem 6 for m = 2 and 3 inputs: every excursion returns within its bound, the gain below its peak.
TEST(MultiInputCmSmc, EveryChannelReturnsWithinTheorem6AndASignSlipIsCaught) {
  const double recorded[] = {0, 0, 0.405, 0.730}, recorded_gain[] = {0, 0, 0.982, 0.999};   // what this seed gave
  for (int m = 2; m <= 3; ++m) {
    analysis::MultiInputCmSmcFamily f;
    f.channels = m;
    const auto good = analysis::check_multi_input_cm_smc(kSeed, 6, false, f);
    for (const auto& c : good)
      std::printf("m = %d, %s: %d excursions, %d violations, worst %.3f; %s\n", m, c.claim.c_str(), c.runs, c.violations,
                  c.worst_ratio, c.note.c_str());
    EXPECT_EQ(good[0].violations, 0) << "m = " << m;
    EXPECT_EQ(good[1].violations, 0) << "m = " << m;
    EXPECT_GE(good[0].runs, 10) << "m = " << m << ": too few excursions to verify anything";
    smcv_test::expect_not_vacuous(good[0].worst_ratio, recorded[m], "Theorem 6's return time per channel");
    smcv_test::expect_not_vacuous(good[1].worst_ratio, recorded_gain[m], "the gain peak per excursion");
  }
  analysis::MultiInputCmSmcFamily f;
  const auto bad = analysis::check_multi_input_cm_smc(kSeed, 6, true, f);
  std::printf("signs slipped: %d of %d excursions late\n", bad[0].violations, bad[0].runs);
  EXPECT_GT(bad[0].violations, 0);
}
