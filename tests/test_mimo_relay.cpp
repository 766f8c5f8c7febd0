// Section 2.1.2 on seeded MIMO plants sigma' = a + B u with a = A0 sigma + d(t), |d_i| <= a_M,i and
// B = (I + Delta) B~, |Delta_ij| < D_ij: every channel reaches zero within (2.84), the gains are
// non-negative (Frobenius-Perron), and gains that ignore the coupling (D's off-diagonal) are caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2113;

MatrixXd random(core::Rng& rng, int r, int c, double lo, double hi) {
  MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = core::uniform(rng, lo, hi);
  return M;
}

struct Campaign {
  int channels = 0, late = 0;
  double worst = 0;
  bool gains_nonnegative = true;
};

// ignore_coupling: the controller is built with D's off-diagonal set to zero (the broken variant);
// the plant's Delta still uses the true D.
Campaign campaign(bool ignore_coupling) {
  core::Rng rng = core::make_rng(kSeed, 1);
  Campaign c;
  for (int run = 0; run < 20; ++run) {
    const int m = 2 + run % 2;
    MatrixXd D = random(rng, m, m, 0, 1);
    D *= 0.6 / Eigen::EigenSolver<MatrixXd>(D).eigenvalues().cwiseAbs().maxCoeff();   // spectral radius 0.6
    MatrixXd Delta = D.array() * random(rng, m, m, -0.99, 0.99).array();
    for (int i = 0; i < m; ++i) Delta(i, i) = -0.99 * D(i, i);   // the worst diagonal: the gain weakened
    const MatrixXd Bn = random(rng, m, m, -1, 1) + 2 * MatrixXd::Identity(m, m);
    const MatrixXd B = (MatrixXd::Identity(m, m) + Delta) * Bn;
    const MatrixXd A0 = random(rng, m, m, -3, 3);
    const VectorXd a_M = random(rng, m, 1, 0.2, 1), mu = random(rng, m, 1, 0.5, 2);
    controllers::MimoRelayParams p{Bn, D, a_M, mu};
    if (ignore_coupling) p.D = D.diagonal().asDiagonal();
    controllers::MimoRelaySmc ctrl(p);
    VectorXd s = random(rng, m, 1, -2, 2);
    const VectorXd s0 = s, rho = VectorXd::Zero(m);
    const double dt = 1e-5;
    VectorXd reached = VectorXd::Constant(m, -1), bound(m);
    for (int i = 0; i < m; ++i) bound(i) = controllers::relay_reaching_time_bound(s0(i), mu(i));
    const double t_end = 1.5 * bound.maxCoeff() + 0.1;
    for (double t = 0; t < t_end; t += dt) {
      const VectorXd a_nom = A0 * s;
      const VectorXd& u = ctrl.step(s, a_nom, rho);
      c.gains_nonnegative &= (ctrl.gains().array() >= 0).all();
      VectorXd d(m);
      for (int i = 0; i < m; ++i) d(i) = a_M(i) * (run % 2 ? core::sgn(s(i)) : std::sin(9 * t + i));   // pushes out
      s += dt * (a_nom + d + B * u);
      for (int i = 0; i < m; ++i)
        if (reached(i) < 0 && std::abs(s(i)) <= 1e-3) reached(i) = t;   // the band: 1e-3, a priori (>> dt k)
    }
    for (int i = 0; i < m; ++i) {
      ++c.channels;
      const double measured = reached(i) < 0 ? 1e9 : reached(i);
      c.late += measured > bound(i) + 2 * dt;
      c.worst = std::max(c.worst, measured / bound(i));
    }
  }
  return c;
}

}  // namespace

TEST(MimoRelay, EveryChannelReachesWithin284AndGainsIgnoringTheCouplingAreCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = campaign(false);
  std::printf("MIMO relay: %d channels, %d late, worst t_r / (2.84) %.3f, gains non-negative %d\n", good.channels,
              good.late, good.worst, good.gains_nonnegative);
  EXPECT_EQ(good.late, 0);
  EXPECT_TRUE(good.gains_nonnegative);
  const auto broken = campaign(true);
  std::printf("gains from D's diagonal only: %d of %d channels late\n", broken.late, broken.channels);
  EXPECT_GT(broken.late, 0);
}

TEST(MimoRelay, RejectsADWithoutANonNegativeSolutionAndStepsDoNotAllocate) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  const VectorXd one = VectorXd::Ones(2);
  EXPECT_THROW(controllers::MimoRelaySmc({I2, (MatrixXd(2, 2) << 0.5, 0.7, 0.7, 0.5).finished(), one, one}),
               core::InvalidParameter);   // spectral radius 1.2 (2.88)
  EXPECT_THROW(controllers::MimoRelaySmc({I2, (MatrixXd(2, 2) << 0.1, -0.2, 0.1, 0.1).finished(), one, one}),
               core::InvalidParameter);   // a negative D_ij
  EXPECT_THROW(controllers::MimoRelaySmc({MatrixXd::Zero(2, 2), 0.1 * I2, one, one}), core::InvalidParameter);
  controllers::MimoRelaySmc c({I2, 0.2 * MatrixXd::Ones(2, 2), one, one});
  const VectorXd s = (VectorXd(2) << 0.3, -0.1).finished(), a = (VectorXd(2) << 1, 2).finished(), r = VectorXd::Zero(2);
  const smcv_test::AllocationCounter news;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += c.step(s, a, r)(0);
  EXPECT_EQ(news.count(), 0);
  // (I - D) k = z by hand: z = a_M + D |a| + mu / sqrt2 = 1 + 0.6 + 0.7071 per row, k = z / (1 - 0.4).
  EXPECT_NEAR(c.gains()(0), (1 + 0.2 * 3 + 1 / std::sqrt(2.0)) / 0.6, 1e-12);
  EXPECT_TRUE(std::isfinite(sum));
}
