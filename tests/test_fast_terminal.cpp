// Section 2.1.6 on seeded double integrators e'' = u + d(t), |d| <= Psi_M: the relay reaches
// sigma = 0 within |sigma0| / eta and the error then reaches zero within (2.142); a manifold with the
// terminal term's sign flipped, and a relay below (2.141)'s bound, must be caught.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/terminal_smc/fast_terminal.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"

using namespace smcv;

namespace {

constexpr unsigned long long kSeed = 2116;

}  // namespace

TEST(FastTerminal, ConvergesWithinReachingPlus2142AndBrokenVariantsAreCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_fast_terminal(kSeed, 20, false);
  std::printf("FTSM: %d runs, %d late, worst time / bound %.3f\n", good.runs, good.violations, good.worst_ratio);
  EXPECT_EQ(good.violations, 0);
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
  EXPECT_FALSE(core::all_hold(controllers::check({1, 1, 1.0, 1, 1e-9})));   // gamma = 1 is not terminal
  EXPECT_FALSE(core::all_hold(controllers::check({1, 0, 0.5, 1, 1e-9})));   // beta = 0
}
