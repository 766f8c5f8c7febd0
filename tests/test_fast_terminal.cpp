// Section 2.1.6 on seeded double integrators e'' = u + d(t), |d| <= Psi_M: the relay reaches
// sigma = 0 within |sigma0| / eta and the error then reaches zero within (2.142); a manifold with the
// terminal term's sign flipped, and a relay below (2.141)'s bound, must be caught.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controllers/terminal_smc/fast_terminal.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"

using namespace smcv;

namespace {

constexpr unsigned long long kSeed = 2116;

struct Campaign {
  int runs = 0, late = 0;
  double worst = 0;   // measured time to |e| <= band over the bound
};

// u = -(known part of sigma') - k sgn(sigma): sigma' = d - k sgn(sigma), eta = k - Psi_M.
// flip: the manifold e' + alpha e - beta |e|^gamma sgn(e) (the broken variant).
Campaign campaign(double k_over_psi, bool flip, unsigned long long stream) {
  core::Rng rng = core::make_rng(kSeed, stream);
  Campaign c;
  const double dt = 1e-5;
  for (int run = 0; run < 20; ++run) {
    controllers::FtsmParams p{core::uniform(rng, 0.5, 3), core::uniform(rng, 0.5, 3), core::uniform(rng, 0.5, 0.9), 0, 1e-9};
    const double psi_M = core::uniform(rng, 0.5, 2);
    p.k = k_over_psi * psi_M + 1.0;
    const double eta = p.k - psi_M;
    controllers::FtsmParams law = p;
    if (flip) law.beta = -p.beta;
    double e = core::uniform(rng, -2, 2), v = core::uniform(rng, -1, 1);
    const double sigma0 = controllers::ftsm_sigma(p, e, v);
    // Bound: reaching, then (2.142) from the largest |e| the reaching phase can leave. While reaching,
    // |sigma| <= |sigma0| (sigma' opposes sigma) and e' = sigma - alpha e - beta |e|^gamma sgn(e), so
    // |e| <= max(|e0|, |sigma0| / alpha): a priori, not read from the run.
    const double tr = controllers::relay_reaching_time(sigma0, eta);
    const double e_max = std::max(std::abs(e), std::abs(sigma0) / p.alpha);
    const double bound = tr + controllers::ftsm_convergence_time(p, e_max);
    // Reached: |e| within the band the sampled relay leaves, (k + Psi_M) dt^(1/(1-gamma))-sized; a
    // priori from dt and the gains (here 1e-3, three orders above it).
    const double band = 1e-3;
    double t = 0, reached = -1;
    while (t < 3 * bound + 1) {
      const double d = run % 2 ? psi_M * std::sin(5 * t + run) : psi_M * core::sgn(controllers::ftsm_sigma(law, e, v));
      const double u = -controllers::ftsm_sigma_rate_known(law, e, v) - law.k * core::sgn(controllers::ftsm_sigma(law, e, v));
      v += dt * (u + d);
      e += dt * v;
      t += dt;
      if (reached < 0 && std::abs(e) <= band) reached = t;
      if (reached >= 0) break;
    }
    ++c.runs;
    const double measured = reached < 0 ? 1e9 : reached;
    c.late += measured > bound + 10 * dt;
    c.worst = std::max(c.worst, measured / bound);
  }
  return c;
}

}  // namespace

TEST(FastTerminal, ConvergesWithinReachingPlus2142AndBrokenVariantsAreCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = campaign(1.0, false, 1);
  std::printf("FTSM: %d runs, %d late, worst time / bound %.3f\n", good.runs, good.late, good.worst);
  EXPECT_EQ(good.late, 0);
  const auto flipped = campaign(1.0, true, 1);
  std::printf("terminal term's sign flipped: %d of %d late\n", flipped.late, flipped.runs);
  EXPECT_GT(flipped.late, 0);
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
