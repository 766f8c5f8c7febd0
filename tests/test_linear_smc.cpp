// Sections 2.1.1-2.1.4 on seeded random controllable systems with matched uncertainty: the regular form,
// the sliding surface by poles and by LQR, and the library's campaigns (analysis/studies/sliding_methods)
// of the unit-vector reaching time (2.39), the boundary layer's ultimate bound and integral SMC, each
// with a broken variant (an undersized gain) that the same check must catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "numerics/slicot.hpp"
#include "controllers/linear_smc/integral_tracking.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "controllers/linear_smc/unmatched.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"
#include "non_vacuity.hpp"
#include "sample_size.hpp"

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
  const auto s = numerics::solve_lyapunov(Acl.transpose(), 0.5 * (W + W.transpose()));
  return s.status.ok ? s.X.trace() : 1e300;
}

}  // namespace

// Checks the plant (2.1), its regular form (2.2)-(2.8) and the surface by LQR (2.12)-(2.16).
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

// Checks the unit-vector law (2.17)-(2.24) under ||xi|| <= xi_M (2.26), its Lyapunov function (2.28) and k_s with the Frobenius norm (2.34).
TEST(LinearSmc, UnitVectorReachesWithinTheBoundAndAnUndersizedGainIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const int runs = smcv_test::sample(20);
  const auto good = analysis::check_unit_vector(kSeed, runs, 1.0);
  std::printf("unit vector, ||xi|| <= xi_M: %d runs, %d exceed (2.39), worst t_r / bound %.3f\n", good.runs,
              good.violations, good.worst_ratio);
  EXPECT_EQ(good.runs, runs);
  EXPECT_EQ(good.violations, 0);
  // The controller sized for xi_M against 4 xi_M: k_s < ||SB|| ||xi|| + gamma, (2.25) fails.
  const auto broken = analysis::check_unit_vector(kSeed, runs, 4.0);
  std::printf("against 4 xi_M: %d of %d exceed (2.39)\n", broken.violations, broken.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.226, "(2.39) reaching time");
    EXPECT_GT(broken.violations, 0);
  }
}

TEST(LinearSmc, StepDoesNotAllocate) {
  core::Rng rng = core::make_rng(kSeed, 3);
  const MatrixXd A = random(rng, 4, 4), B = random(rng, 4, 2);
  const auto rf = controllers::regular_form(A, B);
  controllers::UnitVectorSmc c({A, B, controllers::sliding_surface_by_poles(rf, real_poles(rng, 2)),
                                -MatrixXd::Identity(2, 2), 0.5, 0.2, 0, numerics::Discretization::explicit_euler, 0});
  controllers::UnitVectorSmc ci({A, B, controllers::sliding_surface_by_poles(rf, real_poles(rng, 2)),
                                 -MatrixXd::Identity(2, 2), 0.5, 0.2, 0, numerics::Discretization::implicit, 1e-3});
  const VectorXd x = random(rng, 4, 1), u0 = random(rng, 2, 1);
  controllers::IntegralSmc ismc({A, B, B.transpose(), -MatrixXd::Identity(2, 2), 0.5, 0.2}, x);
  const smcv_test::AllocationCounter news;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += c.step(x)(0) + ci.step(x)(0) + ci.step(1e-4 * x)(0) + ismc.step(x, u0, 1e-3)(0);
  EXPECT_EQ(news.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

// Checks the layer as the thesis writes it, (2.118).
TEST(LinearSmc, BoundaryLayerUltimateBoundHoldsAndTheLayerRemovesTheChattering) {
  const int runs = smcv_test::sample(20);
  const auto good = analysis::check_boundary_layer(kSeed, runs, 1.0);
  std::printf("boundary layer delta = 0.05: %d runs, %d above the ultimate bound, worst ||sigma|| / bound %.3f; %s\n",
              good.runs, good.violations, good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.violations, 0);
  long with_layer = 0, without = 0;
  ASSERT_EQ(std::sscanf(good.note.c_str(), "sign changes of u1: %ld with the layer, %ld without", &with_layer, &without), 2);
  EXPECT_LT(with_layer * 10, without);
  const auto broken = analysis::check_boundary_layer(kSeed, runs, 8.0);   // the bound assumes xi_M; the plant sees 8 xi_M
  std::printf("against 8 xi_M: %d of %d above the bound\n", broken.violations, broken.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.805, "(2.119)-(2.120) ultimate bound");
    EXPECT_GT(broken.violations, 0);
  }
}

// Checks integral SMC on a linear plant (2.105), (2.108)-(2.114), sigma = 0 from t0 (2.115).
TEST(LinearSmc, IntegralSmcStaysOnItsSurfaceFromTheStartAndAnUndersizedGainLeavesIt) {
  const int runs = smcv_test::sample(20);
  const auto good = analysis::check_integral_smc(kSeed, runs, 1.0);
  std::printf("integral SMC: %d runs, %d leave the a priori band, worst sup ||sigma|| / band %.3f\n", good.runs,
              good.violations, good.worst_ratio);
  EXPECT_GE(good.runs, runs * 3 / 4);
  EXPECT_EQ(good.violations, 0);
  const auto broken = analysis::check_integral_smc(kSeed, runs, 6.0);   // k_s sized for xi_M, the plant sees 6 xi_M
  std::printf("against 6 xi_M: %d of %d leave it\n", broken.violations, broken.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.498, "the integral surface's a priori band");
    EXPECT_GT(broken.violations, 0);
  }
}

// Checks the unmatched uncertainty's reduced-order dynamics (2.63)-(2.67): after reaching, ||z1|| stays within
// the envelope of (2.66) for ||f~_u|| <= f_M; the envelope without f~_u (the matched-only claim) is exceeded.
TEST(LinearSmc, UnmatchedUncertaintyStaysWithinTheReducedOrderEnvelopeAndTheMatchedOnlyClaimFails) {
  std::printf("seed %llu\n", kSeed);
  const int runs = smcv_test::sample(6);
  const auto good = analysis::check_unmatched(kSeed, runs, false);
  std::printf("unmatched: %d runs, %d outside, worst ||z1|| / envelope %.3f; %s\n", good.runs, good.violations,
              good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.runs, runs);
  EXPECT_EQ(good.violations, 0);
  const auto broken = analysis::check_unmatched(kSeed, runs, true);
  std::printf("without f~_u: %d of %d outside\n", broken.violations, broken.runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good.worst_ratio, 0.904, "the envelope of (2.66)");
    EXPECT_GT(broken.violations, 0);
  }
}

// The envelope by hand: A_s = -I (2 x 2) gives P = I / 2 (A_s^T P + P A_s = -I), lambda_min = lambda_max = 1/2,
// W = ||z1|| / sqrt2 and W_inf = 2 (1/4) F / sqrt(1/2) = F / sqrt2. So ||z1(t)|| <= F + max(0, ||z1(0)|| - F) e^(-t):
// the exact solution of ||z1||' = -||z1|| + F. From z1(0) = (3, 4), F = 1: 1 + 4 e^-t; at t = 0, 5; at t = 1,
// 2.4715178; and (2.66)'s Hurwitz premise refused for A_s = I.
TEST(LinearSmc, ReducedOrderEnvelopeByHand) {
  const auto env = controllers::reduced_order_envelope(-MatrixXd::Identity(2, 2));
  EXPECT_NEAR((env.P - 0.5 * MatrixXd::Identity(2, 2)).norm(), 0, 1e-15);
  const VectorXd z1 = (VectorXd(2) << 3, 4).finished();
  const double W0 = controllers::envelope_measure(env, z1);
  EXPECT_NEAR(W0, 5 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(controllers::reduced_order_bound(env, W0, 1.0, 0.0), 5.0, 1e-14);
  EXPECT_NEAR(controllers::reduced_order_bound(env, W0, 1.0, 1.0), 1 + 4 * std::exp(-1.0), 1e-14);
  EXPECT_NEAR(controllers::reduced_order_bound(env, 0.0, 1.0, 3.0), 1.0, 1e-14);   // from rest: the ultimate bound F
  EXPECT_THROW(controllers::reduced_order_envelope(MatrixXd::Identity(2, 2)), core::InvalidParameter);
}

TEST(LinearSmc, ImplicitUnitVectorSolvesItsOneStepInclusion) {
  // nu recovered from the implicit and the explicit input at the same x (they differ only in nu versus
  // P2 sigma / ||P2 sigma||) must satisfy sigma+ = (I + dt Upsilon) sigma - dt k_s nu with
  // nu = P2 sigma+ / ||P2 sigma+||, or ||nu|| <= 1 when sigma+ = 0.
  core::Rng rng = core::make_rng(kSeed, 9);
  int on_surface = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const MatrixXd A = random(rng, 4, 4), B = random(rng, 4, 2);
    const auto rf = controllers::regular_form(A, B);
    const MatrixXd S = controllers::sliding_surface_by_poles(rf, real_poles(rng, 2));
    MatrixXd U = -MatrixXd::Identity(2, 2) * core::uniform(rng, 0.5, 2);
    U(0, 1) = core::uniform(rng, -1, 1);   // a non-symmetric Upsilon: P2 not a multiple of I
    const double dt = 1e-2;
    controllers::UnitVectorSmc imp({A, B, S, U, 0.5, 0.2, 0, numerics::Discretization::implicit, dt});
    controllers::UnitVectorSmc exp({A, B, S, U, 0.5, 0.2, 0, numerics::Discretization::explicit_euler, 0});
    const VectorXd x = random(rng, 4, 1) * (trial % 2 ? 1.0 : 1e-3);
    const VectorXd du = imp.step(x) - exp.step(x);
    const VectorXd sigma = S * x, Ps = exp.P2() * sigma;
    const VectorXd nu = Ps / Ps.norm() - (S * B) * du / exp.ks();
    const VectorXd next = sigma + dt * U * sigma - dt * exp.ks() * nu;
    if (next.norm() < 1e-12) {
      ++on_surface;
      EXPECT_LE(nu.norm(), 1 + 1e-9) << trial;
    } else {
      const VectorXd Pn = exp.P2() * next;
      EXPECT_LT((nu - Pn / Pn.norm()).norm(), 1e-9) << trial;
    }
  }
  std::printf("implicit unit vector: %d of 40 steps land on sigma = 0\n", on_surface);
  EXPECT_GT(on_surface, 0);
  EXPECT_LT(on_surface, 40);
}

// Checks integral tracking (2.40)-(2.58), its reaching phase in the form of (2.30).
TEST(LinearSmc, IntegralTrackingReachesFollows255AndItsBrokenVariantsAreCaught) {
  const int runs = smcv_test::sample(16);
  const auto good = analysis::check_integral_tracking(kSeed, runs, 1.0, false);
  ASSERT_EQ(good.size(), 2u);
  std::printf("integral tracking: %d runs, %d exceed (2.39), worst %.3f; invariance %d violated, worst %.3g; %s\n",
              good[0].runs, good[0].violations, good[0].worst_ratio, good[1].violations, good[1].worst_ratio,
              good[1].note.c_str());
  EXPECT_GE(good[0].runs, runs * 3 / 4);
  EXPECT_EQ(good[0].violations, 0);
  EXPECT_EQ(good[1].violations, 0);
  const auto weak = analysis::check_integral_tracking(kSeed, runs, 4.0, false);   // k_s sized for xi_M, the plant sees 4 xi_M
  std::printf("against 4 xi_M: %d of %d exceed (2.39)\n", weak[0].violations, weak[0].runs);
  const auto unmatched = analysis::check_integral_tracking(kSeed, runs, 1.0, true);
  std::printf("unmatched disturbance: zeta1 leaves (2.55)'s bound in %d of %d runs\n", unmatched[1].violations, unmatched[1].runs);
  if constexpr (smcv_test::kWholeSample) {
    smcv_test::expect_not_vacuous(good[0].worst_ratio, 0.158, "integral tracking's (2.39)");
    EXPECT_GT(weak[0].violations, 0);
    EXPECT_GT(unmatched[1].violations, 0);
  }
  // An invariant zero at the origin (C_r x picks a state the input cannot move in steady state) is refused.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3), B(3, 1), C(1, 3);
  A(0, 1) = 1, A(1, 2) = 1;
  B << 0, 0, 1;
  C << 0, 0, 1;   // y = x3 = the derivative of x2: a zero at s = 0
  EXPECT_THROW(controllers::IntegralTrackingSmc({A, B, C, Eigen::VectorXcd::Constant(3, -1.0), -Eigen::MatrixXd::Identity(1, 1), 0.5, 0.2}),
               core::InvalidParameter);
}

// (2.27) in the form the proof of (2.39) needs, Upsilon^T P2 + P2 Upsilon = -I: for the non-symmetric
// Upsilon = [[-1, 10], [0, -1]] dV/dt = sigma^T (Upsilon^T P2 + P2 Upsilon) sigma is -|sigma|^2 and the
// reaching time stays below (2.39) under a matched disturbance pushing V up. With the P2 of the equation
// as printed, Upsilon P2 + P2 Upsilon^T = -I, that matrix is indefinite (eigenvalues near -256 and
// +254): V can grow on the surface's way, and (2.39) does not follow.
TEST(LinearSmc, ANonSymmetricUpsilonGetsThePositiveP2OfTheProof) {
  MatrixXd U(2, 2);
  U << -1, 10, 0, -1;
  const auto printed = numerics::solve_lyapunov(U, MatrixXd::Identity(2, 2));
  ASSERT_TRUE(printed.status.ok);
  const MatrixXd Xp = 0.5 * (printed.X + printed.X.transpose());
  const Eigen::VectorXd rate = Eigen::SelfAdjointEigenSolver<MatrixXd>(U.transpose() * Xp + Xp * U).eigenvalues();
  EXPECT_LT(rate.minCoeff(), -100);
  EXPECT_GT(rate.maxCoeff(), 100);
  core::Rng rng = core::make_rng(kSeed, 27);
  for (int trial = 0; trial < 6; ++trial) {
    const MatrixXd A = random(rng, 4, 4), B = random(rng, 4, 2);
    const MatrixXd S = controllers::sliding_surface_by_poles(controllers::regular_form(A, B), real_poles(rng, 2));
    controllers::UnitVectorSmc c({A, B, S, U, 0.5, 0.2, 0, numerics::Discretization::explicit_euler, 0});
    const MatrixXd& P2 = c.P2();
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(P2).eigenvalues().minCoeff(), 0) << trial;
    EXPECT_LT((U.transpose() * P2 + P2 * U + MatrixXd::Identity(2, 2)).norm(), 1e-9) << trial;
    VectorXd x = random(rng, 4, 1);
    const double bound = c.reaching_time_bound(x), dt = 1e-4;
    ASSERT_TRUE(std::isfinite(bound)) << trial;
    const MatrixXd SB = S * B;
    const double band = 20 * dt * (SB.norm() * 0.5 + c.ks()) * std::sqrt(P2.norm());   // one Euler step's band, a priori
    double t = 0, reached = -1;
    while (t < 2 * bound + 1 && reached < 0) {
      const VectorXd u = c.step(x);
      const VectorXd dir = SB.transpose() * P2 * c.sigma();   // xi_M = 0.5 along the direction raising V
      const VectorXd xi = dir.norm() > 0 ? VectorXd(0.5 * dir / dir.norm()) : VectorXd::Zero(2);
      x += dt * (A * x + B * (u + xi));
      t += dt;
      if (std::sqrt(c.lyapunov(S * x)) <= band) reached = t;
    }
    EXPECT_GT(reached, 0) << trial;
    EXPECT_LE(reached, bound + 2 * dt) << trial << ": reached at " << reached << " s, (2.39) gives " << bound << " s";
  }
}

// (2.39), (2.25) and the boundary layer's ultimate bound by hand, on A = 0, B = I, S = I (sigma = x) and
// the non-symmetric Upsilon = [[-1, 10], [0, -1]]: Upsilon^T P2 + P2 Upsilon = -I is solved by
// P2 = [[1/2, 5/2], [5/2, 51/2]] (entrywise: -2a = -1, 10a - 2b = 0, 20b - 2d = -1), lambda_min(P2) =
// 13 - sqrt(162.5) = 0.25245122. From x0 = (1, 0): V = 1/2 and t_r <= sqrt(1/2) / (gamma sqrt(lambda_min))
// = 2.8146621 s at gamma = 0.5. With xi_M = 0.5, gamma = 0.2: k_s = ||SB||_F xi_M + gamma = sqrt2 / 2 + 0.2
// = 0.9071068, and a layer delta = 0.1 ends in ||sigma|| <= delta ||SB||_F xi_M / (k_s lambda_min) = 0.3087800.
// Tolerances: the hand values' last digit.
TEST(LinearSmc, ReachingTimeGainAndUltimateBoundByHand) {
  MatrixXd U(2, 2);
  U << -1, 10, 0, -1;
  const MatrixXd A = MatrixXd::Zero(2, 2), I = MatrixXd::Identity(2, 2);
  const controllers::UnitVectorSmc c({A, I, I, U, 0.0, 0.5, 0, numerics::Discretization::explicit_euler, 0});
  MatrixXd P2(2, 2);
  P2 << 0.5, 2.5, 2.5, 25.5;
  EXPECT_LT((c.P2() - P2).norm(), 1e-12);
  EXPECT_NEAR(c.reaching_time_bound(VectorXd::Unit(2, 0)), 2.8146621, 1e-7);
  const controllers::UnitVectorSmc layer({A, I, I, U, 0.5, 0.2, 0.1, numerics::Discretization::explicit_euler, 0});
  EXPECT_NEAR(layer.ks(), 0.9071068, 1e-7);
  EXPECT_NEAR(layer.ultimate_sigma_bound(), 0.3087800, 1e-7);
}

// (2.39) for integral tracking (2.59) by hand: with Upsilon = -2 I, P2 = I / 4 solves Upsilon^T P2 + P2
// Upsilon = -I, so sqrt(V(t0)) / (gamma sqrt(lambda_min(P2))) = ||sigma(t0)|| / gamma, sigma(t0) = S zeta(t0)
// with mu(t0) = 0 (read from the controller's first step, before mu moves). k_s = ||S2 B~2||_F xi_M + gamma
// with S2 B~2 = B2 of the regular form, whose Frobenius norm is B's (an orthogonal T). Tolerance 1e-12.
TEST(LinearSmc, IntegralTrackingReachingTimeAndGainByHand) {
  core::Rng rng = core::make_rng(kSeed, 31);
  const MatrixXd A = random(rng, 4, 4), B = random(rng, 4, 2), C = random(rng, 2, 4);
  const VectorXcd poles = (VectorXcd(4) << -1.0, -1.5, -2.0, -2.5).finished();
  controllers::IntegralTrackingSmc c({A, B, C, poles, -2 * MatrixXd::Identity(2, 2), 0.5, 0.2});
  EXPECT_LT((c.P2() - 0.25 * MatrixXd::Identity(2, 2)).norm(), 1e-12);
  const VectorXd x0 = random(rng, 4, 1);
  const double bound = c.reaching_time_bound(x0);
  c.step(x0, VectorXd::Zero(2), 1e-4);
  EXPECT_NEAR(bound, c.sigma().norm() / 0.2, 1e-12 * (1 + bound));
  EXPECT_NEAR(c.ks(), B.norm() * 0.5 + 0.2, 1e-12);
}
