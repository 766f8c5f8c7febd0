// Section 2.1.1 on seeded random controllable systems with matched uncertainty: the regular form, the
// sliding surface by poles and by LQR, the unit-vector controller's reaching time (2.39) and its
// sliding dynamics (2.10), and an undersized gain that the reaching-time check must catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "controllers/design/slicot.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2112;

MatrixXd random(core::Rng& rng, int r, int c) {
  MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = core::uniform(rng, -1, 1);
  return M;
}

VectorXcd real_poles(core::Rng& rng, int k) {
  VectorXcd p(k);
  for (int i = 0; i < k; ++i) p(i) = -core::uniform(rng, 0.5, 3);
  return p;
}

// M of the surface in regular coordinates: S T^T = [S1 S2], M = S2^-1 S1 (2.9).
MatrixXd surface_M(const MatrixXd& S, const controllers::RegularForm& rf) {
  const long m = S.rows(), n = S.cols();
  const MatrixXd Sb = S * rf.T.transpose();
  return Sb.rightCols(m).inverse() * Sb.leftCols(n - m);
}

// The LQR cost of a surface: J = trace X, (A11 - A12 M)^T X + X (A11 - A12 M) + [I; -M]^T Qbar [I; -M] = 0.
double surface_cost(const MatrixXd& M, const controllers::RegularForm& rf, const MatrixXd& Q) {
  const long m = M.rows(), r = M.cols();
  const MatrixXd Acl = rf.A_bar.topLeftCorner(r, r) - rf.A_bar.topRightCorner(r, m) * M;
  MatrixXd E(r + m, r);
  E << MatrixXd::Identity(r, r), -M;
  const MatrixXd W = E.transpose() * (rf.T * Q * rf.T.transpose()) * E;
  const auto s = design::solve_lyapunov(Acl.transpose(), 0.5 * (W + W.transpose()));
  return s.status.ok ? s.X.trace() : 1e300;
}

}  // namespace

TEST(LinearSmc, RegularFormAndSurfaces) {
  core::Rng rng = core::make_rng(kSeed, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 4 + trial % 3, m = 1 + trial % 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    EXPECT_LT((rf.T * rf.T.transpose() - MatrixXd::Identity(n, n)).norm(), 1e-12);
    EXPECT_LT((rf.T * B).topRows(n - m).norm(), 1e-12 * B.norm()) << "T B = [0; B2] (2.4)";
    EXPECT_LT((rf.A_bar - rf.T * A * rf.T.transpose()).norm(), 1e-12);
    // By poles: eig(A11 - A12 M) are the requested ones (2.10).
    const VectorXcd poles = real_poles(rng, n - m);
    const MatrixXd S = controllers::sliding_surface_by_poles(rf, poles);
    const MatrixXd M = surface_M(S, rf);
    const MatrixXd Acl = rf.A_bar.topLeftCorner(n - m, n - m) - rf.A_bar.topRightCorner(n - m, m) * M;
    std::vector<double> got, want;
    const VectorXcd eig = Eigen::EigenSolver<MatrixXd>(Acl).eigenvalues();
    for (int i = 0; i < eig.size(); ++i) got.push_back(eig(i).real());
    for (int i = 0; i < n - m; ++i) want.push_back(poles(i).real());
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    for (int i = 0; i < n - m; ++i) EXPECT_NEAR(got[i], want[i], 1e-6 * (1 + std::abs(want[i])));
    // By LQR: the surface minimizes (2.11) among surfaces: every small perturbation of M costs more.
    const MatrixXd G = random(rng, n, n);
    const MatrixXd Q = G * G.transpose() + MatrixXd::Identity(n, n);
    const MatrixXd Ml = surface_M(controllers::sliding_surface_by_lqr(rf, Q), rf);
    const double J = surface_cost(Ml, rf, Q);
    for (int k = 0; k < 8; ++k)
      EXPECT_GT(surface_cost(Ml + 1e-3 * random(rng, m, n - m), rf, Q), J) << "trial " << trial;
  }
  // Bad input: a non-Hurwitz request, too few poles, a rank-deficient B.
  const MatrixXd A = random(rng, 3, 3), B = random(rng, 3, 1);
  const auto rf = controllers::regular_form(A, B);
  EXPECT_THROW(controllers::sliding_surface_by_poles(rf, (VectorXcd(2) << -1.0, 0.5).finished()), core::InvalidParameter);
  EXPECT_THROW(controllers::sliding_surface_by_poles(rf, (VectorXcd(1) << -1.0).finished()), core::InvalidParameter);
  EXPECT_THROW(controllers::regular_form(A, MatrixXd::Zero(3, 1)), core::InvalidParameter);
}

namespace {

struct ReachResult {
  int runs = 0, exceeded = 0;
  double worst_ratio = 0;   // measured reaching time / bound
  double worst_sliding = 0; // largest ||z1|| growth after reaching (relative), must stay <= 1
};

// 20 seeded runs of the unit-vector controller on random plants; the uncertainty is matched, of size
// `xi_scale` xi_M, half the runs adversarial (pushing sigma out), half sinusoidal.
ReachResult reaching_campaign(double xi_scale, unsigned long long stream) {
  core::Rng rng = core::make_rng(kSeed, stream);
  ReachResult out;
  for (int run = 0; run < 20; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    controllers::UnitVectorParams p{A, B, controllers::sliding_surface_by_poles(rf, real_poles(rng, n - m)),
                                    -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2), 0.5, 0.2, 0};
    controllers::UnitVectorSmc c(p);
    VectorXd x = 2 * random(rng, n, 1);
    const double bound = c.reaching_time_bound(x), dt = 2e-4;
    const MatrixXd SB = p.S * p.B;
    // Reached: sqrt(V) within ten times the band one Euler step of the discontinuous law can leave (a
    // priori, from dt and the gains; the measured time to that band is below the time to sigma = 0).
    const double band = 2 * dt * (SB.norm() * xi_scale * p.xi_M + c.ks()) * std::sqrt(c.P2().norm()) * 10;
    double t = 0, reached = -1;
    const bool adversarial = run % 2 == 0;
    while (t < 3 * bound + 1) {
      const VectorXd& u = c.step(x);
      VectorXd xi(m);
      if (adversarial) {
        const VectorXd dir = SB.transpose() * c.P2() * c.sigma();
        xi = dir.norm() > 0 ? VectorXd(xi_scale * p.xi_M * dir / dir.norm()) : VectorXd::Zero(m);
      } else {
        xi << std::sin(3 * t + run), std::cos(3 * t + run);
        xi *= xi_scale * p.xi_M;
      }
      x += dt * (A * x + B * (u + xi));
      t += dt;
      if (reached < 0 && std::sqrt(c.lyapunov(p.S * x)) <= band) reached = t;
    }
    ++out.runs;
    const double measured = reached < 0 ? 1e9 : reached;
    out.worst_ratio = std::max(out.worst_ratio, measured / (bound + 2 * dt));
    out.exceeded += measured > bound + 2 * dt;
  }
  return out;
}

}  // namespace

TEST(LinearSmc, UnitVectorReachesWithinTheBoundAndAnUndersizedGainIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = reaching_campaign(1.0, 2);
  std::printf("unit vector, ||xi|| <= xi_M: %d runs, %d exceed (2.39), worst t_r / bound %.3f\n", good.runs,
              good.exceeded, good.worst_ratio);
  EXPECT_EQ(good.exceeded, 0);
  // The controller sized for xi_M against 4 xi_M: k_s < ||SB|| ||xi|| + gamma, (2.25) fails.
  const auto broken = reaching_campaign(4.0, 2);
  std::printf("against 4 xi_M: %d of %d exceed (2.39), worst t_r / bound %.3g\n", broken.exceeded, broken.runs,
              broken.worst_ratio);
  EXPECT_GT(broken.exceeded, 0);
}

TEST(LinearSmc, StepDoesNotAllocate) {
  core::Rng rng = core::make_rng(kSeed, 3);
  const MatrixXd A = random(rng, 4, 4), B = random(rng, 4, 2);
  const auto rf = controllers::regular_form(A, B);
  controllers::UnitVectorSmc c({A, B, controllers::sliding_surface_by_poles(rf, real_poles(rng, 2)),
                                -MatrixXd::Identity(2, 2), 0.5, 0.2, 0});
  const VectorXd x = random(rng, 4, 1), u0 = random(rng, 2, 1);
  controllers::IntegralSmc ismc({A, B, B.transpose(), -MatrixXd::Identity(2, 2), 0.5, 0.2}, x);
  const smcv_test::AllocationCounter news;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += c.step(x)(0) + ismc.step(x, u0, 1e-3)(0);
  EXPECT_EQ(news.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

namespace {

struct LayerResult {
  int runs = 0, exceeded = 0;
  double worst_ratio = 0;                // sup ||sigma|| over the last second / the ultimate bound
  long switches_layer = 0, switches_relay = 0;   // sign changes of u(0), with and without the layer
};

// The boundary layer (2.119)-(2.120) with delta = 0.05 on 20 seeded plants, the uncertainty
// sinusoidal of size xi_scale xi_M; the same runs without the layer count the chattering.
LayerResult layer_campaign(double xi_scale) {
  core::Rng rng = core::make_rng(kSeed, 4);
  LayerResult out;
  for (int run = 0; run < 20; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    const MatrixXd S = controllers::sliding_surface_by_poles(rf, real_poles(rng, n - m));
    const MatrixXd U = -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2);
    const VectorXd x0 = 2 * random(rng, n, 1);
    double sup_tail = 0, bound = 0;
    for (double delta : {0.05, 0.0}) {
      controllers::UnitVectorSmc c({A, B, S, U, 0.5, 0.2, delta});
      const double t_end = c.reaching_time_bound(x0) + 3, dt = 2e-4;
      VectorXd x = x0;
      double prev = 0, t = 0;
      long switches = 0;
      while (t < t_end) {
        const VectorXd& u = c.step(x);
        if (u(0) * prev < 0) ++switches;
        prev = u(0);
        VectorXd xi(m);
        xi << std::sin(7 * t + run), std::cos(7 * t + run);
        x += dt * (A * x + B * (u + xi_scale * 0.5 * xi));
        t += dt;
        if (delta > 0 && t > t_end - 1) sup_tail = std::max(sup_tail, (S * x).norm());
      }
      if (delta > 0) {
        bound = c.ultimate_sigma_bound();
        out.switches_layer += switches;
      } else {
        out.switches_relay += switches;
      }
    }
    ++out.runs;
    // Tolerance from dt: one Euler step of the smooth law moves sigma by at most dt ||sigma'||, far
    // below the bound here; 1e-6 absolute covers the rounding of the norm.
    out.exceeded += sup_tail > bound + 1e-6;
    out.worst_ratio = std::max(out.worst_ratio, sup_tail / bound);
  }
  return out;
}

}  // namespace

TEST(LinearSmc, BoundaryLayerUltimateBoundHoldsAndTheLayerRemovesTheChattering) {
  const auto good = layer_campaign(1.0);
  std::printf("boundary layer delta = 0.05: %d runs, %d above the ultimate bound, worst ||sigma|| / bound %.3f; "
              "sign changes of u1 %ld with the layer, %ld without\n", good.runs, good.exceeded, good.worst_ratio,
              good.switches_layer, good.switches_relay);
  EXPECT_EQ(good.exceeded, 0);
  EXPECT_LT(good.switches_layer * 10, good.switches_relay);
  const auto broken = layer_campaign(8.0);   // the bound assumes xi_M; the plant sees 8 xi_M
  std::printf("against 8 xi_M: %d of %d above the bound\n", broken.exceeded, broken.runs);
  EXPECT_GT(broken.exceeded, 0);
}

namespace {

// Integral SMC on 20 seeded plants with an LQR nominal law: sup ||sigma|| over the run, against the
// a priori band 2 dt (k_s + ||GB|| ||xi||_max) that one Euler step of the unit vector can open.
struct IsmcResult {
  int runs = 0, exceeded = 0;
  double worst_ratio = 0;
};

IsmcResult ismc_campaign(double xi_scale) {
  core::Rng rng = core::make_rng(kSeed, 5);
  IsmcResult out;
  for (int run = 0; run < 20; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto lqr = design::solve_care(A, B, MatrixXd::Identity(n, n), MatrixXd::Identity(m, m));
    EXPECT_TRUE(lqr.status.ok) << lqr.status.what;
    const MatrixXd G = B.transpose();   // G B = B^T B nonsingular
    const VectorXd x0 = 2 * random(rng, n, 1);
    controllers::IntegralSmc c({A, B, G, -MatrixXd::Identity(m, m), 0.5, 0.2}, x0);
    const double dt = 2e-4;
    const double band = 2 * dt * (c.ks() + (G * B).norm() * xi_scale * 0.5);
    VectorXd x = x0;
    double sup = 0;
    for (double t = 0; t < 5; t += dt) {
      const VectorXd u0 = -lqr.K * x;
      const VectorXd& u = c.step(x, u0, dt);
      sup = std::max(sup, c.sigma().norm());
      VectorXd xi(m);
      xi << std::sin(2 * t + run), std::cos(3 * t);
      xi *= xi_scale * 0.5 / std::sqrt(2.0);
      x += dt * (A * x + B * (u + xi));
    }
    ++out.runs;
    out.exceeded += sup > band;
    out.worst_ratio = std::max(out.worst_ratio, sup / band);
  }
  return out;
}

}  // namespace

TEST(LinearSmc, IntegralSmcStaysOnItsSurfaceFromTheStartAndAnUndersizedGainLeavesIt) {
  const auto good = ismc_campaign(1.0);
  std::printf("integral SMC: %d runs, %d leave the a priori band, worst sup ||sigma|| / band %.3f\n", good.runs,
              good.exceeded, good.worst_ratio);
  EXPECT_EQ(good.exceeded, 0);
  const auto broken = ismc_campaign(6.0);   // k_s sized for xi_M, the plant sees 6 xi_M
  std::printf("against 6 xi_M: %d of %d leave it\n", broken.exceeded, broken.runs);
  EXPECT_GT(broken.exceeded, 0);
}
