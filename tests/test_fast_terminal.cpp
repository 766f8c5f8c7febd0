// Section 2.1.6 on seeded double integrators e'' = u + d(t), |d| <= Psi_M: the relay reaches
// sigma = 0 within |sigma0| / eta and the error then reaches zero within (2.142); a manifold with the
// terminal term's sign flipped, and a relay below (2.141)'s bound, must be caught.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/terminal_smc/fast_terminal.hpp"
#include "controllers/terminal_smc/terminal_chain.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "non_vacuity.hpp"
#include "sample_size.hpp"

using namespace smcv;

namespace {

constexpr unsigned long long kSeed = 2116;

}  // namespace

// Checks the relative-degree-two output (2.136)-(2.139) under |Psi| <= Psi_M, Gamma in [Gamma_m, Gamma_M] (2.140).
TEST(FastTerminal, ConvergesWithinReachingPlus2142AndBrokenVariantsAreCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_fast_terminal(kSeed, 20, false);
  std::printf("FTSM: %d runs, %d late, worst time / bound %.3f\n", good.runs, good.violations, good.worst_ratio);
  EXPECT_EQ(good.violations, 0);
  smcv_test::expect_not_vacuous(good.worst_ratio, 0.831, "reaching time + (2.142)");
  const auto flipped = analysis::check_fast_terminal(kSeed, 20, true);
  std::printf("terminal term's sign flipped: %d of %d late\n", flipped.violations, flipped.runs);
  EXPECT_GT(flipped.violations, 0);
}

TEST(FastTerminal, ConvergenceTimeIsTheSolutionOfTheSlidingDynamics) {
  // e' = -alpha e - beta |e|^gamma sgn(e) integrated finely against (2.142).
  core::Rng rng = core::make_rng(kSeed, 2);
  for (int trial = 0; trial < 20; ++trial) {
    const controllers::FtsmParams p{core::uniform(rng, 0.2, 3), core::uniform(rng, 0.2, 3), core::uniform(rng, 0.3, 0.9), 1, 1e-12};
    double e = core::uniform(rng, 0.1, 3), t = 0;
    const double tau = controllers::ftsm_convergence_time(p, e), dt = 1e-6 * (1 + tau);
    while (e > 0) {
      e -= dt * (p.alpha * e + p.beta * std::pow(e, p.gamma));
      t += dt;
    }
    EXPECT_NEAR(t, tau, 1e-3 * tau + 2 * dt) << "trial " << trial;
  }
  EXPECT_FALSE(core::all_hold(controllers::check(controllers::FtsmParams{1, 1, 1.0, 1, 1e-9})));   // gamma = 1 is not terminal
  EXPECT_FALSE(core::all_hold(controllers::check(controllers::FtsmParams{1, 0, 0.5, 1, 1e-9})));   // beta = 0
}

// Checks the chain's sigma1 (2.143).
TEST(TerminalChain, ConvergesWithinReachingPlusTwice2142AndAnUndersizedRelayIsCaught) {
  const int runs = smcv_test::sample(20);
  const auto good = analysis::check_terminal_chain(kSeed, runs, 1.0);
  std::printf("terminal chain r = 3: %d runs, %d late, worst time / bound %.3f; %s\n", good.runs, good.violations,
              good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.violations, 0);
  const auto weak = analysis::check_terminal_chain(kSeed, runs, 0.3);   // k = 0.3 (Psi_M + eta) < Psi_M for Psi_M >= 0.43
  std::printf("relay gain 0.3 k: %d of %d late\n", weak.violations, weak.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.800, "the chain's reaching time + twice (2.142)");
    EXPECT_GT(weak.violations, 0);
  }
}

// Checks the chain (2.143) for r = 4 and 5: sigma_{r-2} reached and r - 1 successive (2.142), the error kept in the band
// (few runs: a run of r = 5 simulates up to 100 s at dt = 1e-5; the report runs the scenario's count).
TEST(TerminalChain, HigherOrdersConvergeWithinTheirBoundsAndAnUndersizedRelayIsCaught) {
  const int runs[] = {0, 0, 0, 0, smcv_test::sample(8), smcv_test::sample(5)};
  const double recorded[] = {0, 0, 0, 0, 0.842, 0.844};   // the worst ratios this seed gave
  for (int r = 4; r <= 5; ++r) {
    const auto good = analysis::check_terminal_chain(kSeed, runs[r], 1.0, {}, r);
    std::printf("terminal chain r = %d: %d runs, %d late, worst time / bound %.3f; %s\n", r, good.runs, good.violations,
                good.worst_ratio, good.note.c_str());
    EXPECT_EQ(good.violations, 0) << "r = " << r;
    EXPECT_GE(good.runs, runs[r] / 2) << "r = " << r << ": too many runs met the singularity to verify anything";
    if constexpr (smcv_test::kWholeSample) {
      smcv_test::expect_not_vacuous(good.worst_ratio, recorded[r], "the chain's reaching time + (r - 1) x (2.142)");
    }
  }
  const auto weak = analysis::check_terminal_chain(kSeed, smcv_test::sample(4), 0.3, {}, 4);
  std::printf("r = 4, relay gain 0.3 k: %d of %d late\n", weak.violations, weak.runs);
  if constexpr (smcv_test::kWholeSample) {
    EXPECT_GT(weak.violations, 0);
  }
}

TEST(TerminalChain, Check2144RejectsExponentsOutsideTheirIntervals) {
  controllers::TerminalChainParams p{{1, 1}, {1, 1}, {0.8, 0.7}, 1, 1e-9};
  EXPECT_TRUE(core::all_hold(controllers::check(p)));
  p.gamma = {0.6, 0.7};   // gamma0 <= 2/3
  EXPECT_FALSE(core::all_hold(controllers::check(p)));
  p.gamma = {0.8, 0.5};   // gamma1 <= 1/2
  EXPECT_FALSE(core::all_hold(controllers::check(p)));
  // r = 5: gamma_j in ((4 - j) / (5 - j), 1) = (0.8, 1), (0.75, 1), (2/3, 1), (1/2, 1)
  controllers::TerminalChainParams q5{{1, 1, 1, 1}, {1, 1, 1, 1}, {0.85, 0.8, 0.7, 0.6}, 1, 1e-9};
  EXPECT_TRUE(core::all_hold(controllers::check(q5)));
  q5.gamma[1] = 0.74;   // below 3/4 for j = 1, r = 5 (inside r = 3's interval for gamma_1)
  EXPECT_FALSE(core::all_hold(controllers::check(q5)));
  q5.gamma[1] = 0.8;
  q5.beta.pop_back();   // r - 1 of each
  EXPECT_FALSE(core::all_hold(controllers::check(q5)));
  EXPECT_TRUE(core::all_hold(controllers::check(controllers::TerminalChainParams{{1}, {1}, {0.7}, 1, 1e-9})));   // r = 2
  const controllers::TerminalChainParams r7{std::vector<double>(6, 1), std::vector<double>(6, 1), std::vector<double>(6, 0.9), 1, 1e-9};
  EXPECT_FALSE(core::all_hold(controllers::check(r7)));   // r = 7 > kMaxChainOrder
}

// Each sigma_j of (2.143) from its definition: sigma_j = sigma_{j-1}' + ..., the rate by central differences of the
// level below along e(t) = 0.5 + sin t (all derivatives known), for r = 3, 4, 5.
TEST(TerminalChain, EachLevelIsTheRateOfTheOneBelowPlusItsTerminalTerms) {
  const double h = 1e-5, t0 = 0.3;
  for (int r = 3; r <= 5; ++r) {
    controllers::TerminalChainParams q{{}, {}, {}, 1, 1e-12};
    for (int j = 0; j <= r - 2; ++j) {
      const double lo = static_cast<double>(r - j - 1) / (r - j);
      q.alpha.push_back(1.2 - 0.1 * j);
      q.beta.push_back(0.7 + 0.2 * j);
      q.gamma.push_back(lo + 0.6 * (1 - lo));
    }
    auto at = [&](double t) {
      std::array<double, 6> d{};
      for (int k = 0; k < r; ++k) d[k] = std::sin(t + k * std::numbers::pi / 2) + (k == 0 ? 0.5 : 0);
      return controllers::terminal_chain(q, {d.data(), static_cast<std::size_t>(r)});
    };
    const auto s = at(t0);
    auto phi = [](double x, double g) { return std::copysign(std::pow(std::abs(x), g), x); };
    // sigma_0 by (2.143) itself; each level from the one below (its rate by differences of the level below).
    EXPECT_NEAR(s.sigma[0], std::cos(t0) + q.alpha[0] * (0.5 + std::sin(t0)) + q.beta[0] * phi(0.5 + std::sin(t0), q.gamma[0]), 1e-12);
    for (int j = 0; j <= r - 2; ++j) {
      const double diff = (at(t0 + h).sigma[j] - at(t0 - h).sigma[j]) / (2 * h);
      // the top rate is known without e^(r) = sin(t + r pi / 2)
      const double rate = j < r - 2 ? s.rate[j] : s.top_rate_known + std::sin(t0 + r * std::numbers::pi / 2);
      EXPECT_NEAR(rate, diff, 1e-6 * (1 + std::abs(diff))) << "r = " << r << ", j = " << j;
      if (j >= 1) {
        EXPECT_NEAR(s.sigma[j], s.rate[j - 1] + q.alpha[j] * s.sigma[j - 1] + q.beta[j] * phi(s.sigma[j - 1], q.gamma[j]), 1e-12)
            << "r = " << r << ", j = " << j;
      }
    }
  }
}

// The chain's bound by hand, alpha = (1, 2), beta = (1, 1), gamma = (0.75, 0.6) (inside (2.144)), eta = 1, from
// e = 0.5, e' = e'' = 0: sigma0 = 0.5 + 0.5^0.75 = 1.0946036 (2.138), sigma0' = 0, sigma1 = 2 x 1.0946036 +
// 1.0946036^0.6 = 3.2449402 (2.143). sigma1 reaches 0 within 3.2449402 / eta; sigma0 then starts below
// S = max(|sigma0|, |sigma1| / alpha1) = 1.6224701 and e below E = max(|e|, S / alpha0) = 1.6224701, each
// converging within (2.142): ln(2 x 1.6224701^0.4 + 1) / 0.8 = 1.5396695 and ln(1.6224701^0.25 + 1) / 0.25 =
// 3.0218781. Total 7.8064878 s (without E's second term, 7.2256202 s: too short for this start).
TEST(TerminalChain, TimeBoundByHand) {
  const controllers::TerminalChainParams p{{1, 2}, {1, 1}, {0.75, 0.6}, 1, 1e-12};
  const std::array<double, 3> start{0.5, 0, 0};
  EXPECT_NEAR(controllers::terminal_chain_time_bound(p, start, 1), 7.806487795067113, 1e-12);
}

// r = 4 by hand, alpha = (1, 2, 2), beta = (1, 1, 1), gamma = (0.8, 0.75, 0.6) (inside (2.144): 3/4, 2/3, 1/2), eta = 1, from
// e = 0.5, e' = e'' = e''' = 0 (every rate vanishes): sigma0 = 0.5 + 0.5^0.8 = 1.0743492, sigma1 = 2 sigma0 + sigma0^0.75 =
// 3.2039574, sigma2 = 2 sigma1 + sigma1^0.6 = 8.4189147 (2.143). Reaching 8.4189147 s; B1 = max(sigma1, sigma2 / 2) =
// 4.2094574, B0 = max(sigma0, B1 / 2) = 2.1047287, B_e = max(0.5, B0 / 1) = 2.1047287; (2.142) from each:
// ln(2 B1^0.4 + 1) / 0.8 = 1.8950142, ln(2 B0^0.25 + 1) / 0.5 = 2.4528127, ln(B_e^0.2 + 1) / 0.2 = 3.8516618. Total 16.6184034 s.
TEST(TerminalChain, TimeBoundByHandForRelativeDegreeFour) {
  const controllers::TerminalChainParams p{{1, 2, 2}, {1, 1, 1}, {0.8, 0.75, 0.6}, 1, 1e-12};
  const std::array<double, 4> start{0.5, 0, 0, 0};
  EXPECT_NEAR(controllers::terminal_chain_time_bound(p, start, 1), 16.618403394527068, 1e-11);
}

TEST(FastTerminal, TwoLinkRobotJointsConvergeWithinTheBoundAndAFlippedManifoldIsCaught) {
  // Chapter 5's robot under computed torque, the relay gain from the certified sup |Psi_j|.
  const auto good = analysis::check_robot_fast_terminal(kSeed, 8, false);
  std::printf("robot FTSM: %d joint runs, %d late, worst %.3f; %s\n", good.runs, good.violations, good.worst_ratio,
              good.note.c_str());
  EXPECT_GE(good.runs, 12);   // most runs stay in the operating box
  EXPECT_EQ(good.violations, 0);
  smcv_test::expect_not_vacuous(good.worst_ratio, 0.431, "the robot joints' reaching time + (2.142)");
  const auto flipped = analysis::check_robot_fast_terminal(kSeed, 8, true);
  std::printf("terminal term's sign flipped: %d of %d late\n", flipped.violations, flipped.runs);
  EXPECT_GT(flipped.violations, 0);
}
