// Section 2.2 on seeded test systems and named examples: each observer's claim holds with its gain and
// is caught below it (the broken variants), the existence conditions refuse what cannot work (an
// unobservable pair, a failed matching condition, an unstable invariant zero, an infeasible LMI), the
// differentiator's published gains, exponents and implicit step, and the step functions do not allocate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_observers/differentiator_accuracy.hpp"
#include "analysis/studies/sliding_observers/observer_checks.hpp"
#include "core/errors.hpp"
#include "estimators/sliding_observers/barbot_observer.hpp"
#include "estimators/sliding_observers/edwards_spurgeon.hpp"
#include "estimators/sliding_observers/levant_differentiator.hpp"
#include "estimators/sliding_observers/utkin_observer.hpp"
#include "estimators/sliding_observers/walcott_zak.hpp"
#include "non_vacuity.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2202;

struct Motor {
  MatrixXd A = MatrixXd(3, 3), B = MatrixXd(3, 1), C = MatrixXd(2, 3);
  Motor() {
    A << 0, 1, 0, 0, -10, 1, 0, -0.02, -2;
    B << 0, 0, 2;
    C << 1, 0, 0, 0, 0, 1;
  }
};

const analysis::ObservedSystem& motor() {
  static const Motor m;
  static const analysis::ObservedSystem s{"DC motor", m.A, m.B, m.C, m.B};
  return s;
}

}  // namespace

TEST(LevantDifferentiator, GainsMatchThePublishedNonRecursiveTable) {
  const auto lambda = estimators::levant_2003_lambdas();
  // Levant (2003), the recursive form's lambda_0 ... lambda_5 as printed there.
  const estimators::DifferentiatorState printed{1.1, 1.5, 2, 3, 5, 8};
  for (std::size_t i = 0; i < printed.size(); ++i) EXPECT_EQ(lambda[i], printed[i]) << "lambda_" << i;
  const std::vector<std::vector<double>> table = {{1.1, 1.5}, {1.1, 2.12, 2}, {1.1, 3.06, 4.16, 3}, {1.1, 4.57, 9.30, 10.03, 5}};
  for (std::size_t n = 1; n <= 4; ++n) {
    const auto lt = estimators::non_recursive_gains(lambda, static_cast<int>(n));
    for (std::size_t i = 0; i <= n; ++i) EXPECT_NEAR(lt[i], table[n - 1][i], 0.006) << "n = " << n << ", i = " << i;
  }
}

TEST(LevantDifferentiator, BadParametersAreRefused) {
  using estimators::DifferentiatorForm;
  const auto lambda = estimators::levant_2003_lambdas();
  const auto ex = numerics::Discretization::explicit_euler, im = numerics::Discretization::implicit;
  for (int order : {0, 6, -1}) EXPECT_THROW(estimators::LevantDifferentiator({order, 1, lambda, DifferentiatorForm::recursive, ex}), core::InvalidParameter);
  for (double L : {0.0, -1.0, std::nan("")}) EXPECT_THROW(estimators::LevantDifferentiator({2, L, lambda, DifferentiatorForm::recursive, ex}), core::InvalidParameter);
  auto bad = lambda;
  bad[2] = 0;
  EXPECT_THROW(estimators::LevantDifferentiator({2, 1, bad, DifferentiatorForm::recursive, ex}), core::InvalidParameter);
  EXPECT_NO_THROW(estimators::LevantDifferentiator({1, 1, bad, DifferentiatorForm::recursive, ex}));   // lambda_2 unused at n = 1
  EXPECT_THROW(estimators::LevantDifferentiator({2, 1, lambda, DifferentiatorForm::recursive, im}), core::InvalidParameter);
  EXPECT_THROW(estimators::LevantDifferentiator({2, 1, lambda, DifferentiatorForm::non_recursive, im, true}), core::InvalidParameter);
}

// Checks the sampling exponent's fit of (2.185)-(2.188) (Levant 2003's accuracy, unnumbered in the thesis).
TEST(LevantDifferentiator, ExponentsMatchTheTheoryAndAnUndersizedLastGainIsCaught) {
  std::printf("seed %llu\n", kSeed);
  analysis::DifferentiatorSetting s{1, 20, {0.02, 0.01, 0.005, 0.0025}, {1e-7, 1e-6, 1e-5, 1e-4}, 1e-4, {1, 2, 3, 4, 5}};
  const auto rows = analysis::measure_exponents(s, kSeed);
  const auto checks = analysis::check_exponents(rows, 0.25);
  for (const auto& c : checks) std::printf("%s: %d of %d off; %s\n", c.claim.c_str(), c.violations, c.runs, c.note.c_str());
  EXPECT_EQ(checks[0].violations, 0);
  EXPECT_EQ(checks[1].violations, 0);
  // Plain Euler: O(tau) in z_1 whatever n (the thesis's equations sampled as they stand).
  for (const auto& r : rows) {
    if (r.order >= 2 && r.derivative == 1) {
      EXPECT_LT(r.euler_tau, 1.3) << "n = " << r.order;
    }
  }
  // lambda_0 L below |f^(n+1)| <= 0.8 L: z_n cannot follow, the tau exponents break.
  const auto broken = analysis::check_exponents(analysis::measure_exponents(s, kSeed, 0.3), 0.25);
  std::printf("lambda_0 x 0.3: %d of %d tau exponents off\n", broken[0].violations, broken[0].runs);
  EXPECT_GT(broken[0].violations, 0);
}

TEST(LevantDifferentiator, ImplicitStepLandsOnTheSampleAndChattersLess) {
  analysis::DifferentiatorSetting s{1, 20, {0.02, 0.005}, {1e-6, 1e-5}, 1e-4, {1, 2, 3, 4, 5}};
  const auto rows = analysis::compare_differentiator_discretizations(s, kSeed);
  for (const auto& r : rows)
    std::printf("n = %d %-9s tau %.3g: |z1 - f'| %.3g, chattering %.3g\n", r.order, r.discretization.c_str(), r.tau, r.error[1], r.chattering);
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].discretization == "implicit") {
      const auto& ex = rows[k - 2];   // the same order and tau, explicit (the table's order: explicit taus, then implicit)
      ASSERT_EQ(ex.discretization, "explicit");
      ASSERT_EQ(ex.tau, rows[k].tau);
      EXPECT_LT(rows[k].chattering, ex.chattering) << "n = " << rows[k].order << ", tau = " << rows[k].tau;
    }
  // The implicit step's first output at e = 0: a constant signal stays exactly at the origin.
  estimators::LevantDifferentiator d({3, 1, estimators::levant_2003_lambdas(), estimators::DifferentiatorForm::non_recursive,
                                      numerics::Discretization::implicit});
  d.reset(2.0);
  for (int k = 0; k < 100; ++k) d.step(2.0, 0.01);
  EXPECT_DOUBLE_EQ(d.z()[0], 2.0);
  EXPECT_DOUBLE_EQ(d.z()[1], 0.0);
}

TEST(UtkinObserver, SlidesFromT0AndAnUndersizedGainIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_utkin(motor(), kSeed, 8, 1.0);
  for (const auto& c : good) std::printf("%s: %d of %d, worst %.3f; %s\n", c.claim.c_str(), c.violations, c.runs, c.worst_ratio, c.note.c_str());
  EXPECT_EQ(good[0].violations, 0);
  EXPECT_EQ(good[1].violations, 0);
  smcv_test::expect_not_vacuous(good[0].worst_ratio, 0.833, "Utkin's sampled sliding band");
  smcv_test::expect_not_vacuous(good[1].worst_ratio, 0.993, "Utkin's ||e1|| envelope");
  const auto weak = analysis::check_utkin(motor(), kSeed, 8, 0.2);
  std::printf("rho x 0.2: %d of %d leave the band\n", weak[0].violations, weak[0].runs);
  EXPECT_GT(weak[0].violations, 0);
}

// required_rho by hand: with C = [0 1] the output coordinates are x itself (up to the sign of x1), A21 = -2
// and P_s a scalar, so sqrt(a^T P_s^-1 a) sqrt(lambda_max(P_s)) ||e1(t0)|| = |A21| |e1(t0)| = 2 x 0.5 = 1.
TEST(UtkinObserver, RequiredGainByHand) {
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -2, -3;
  B << 0, 1;
  C << 0, 1;
  Eigen::VectorXcd poles(1);
  poles << std::complex<double>(-4, 0);
  const estimators::UtkinObserver obs({A, B, C, poles, 1});
  EXPECT_NEAR(obs.required_rho(0.5), 1.0, 1e-12);
}

TEST(UtkinObserver, RefusesAnUnobservablePair) {
  const Motor m;
  MatrixXd C(2, 3);
  C << 0, 1, 0, 0, 0, 1;   // speed and current: the angle is never seen
  Eigen::VectorXcd poles(1);
  poles(0) = -3;
  try {
    estimators::UtkinObserver({m.A, m.B, C, poles, 1});
    FAIL() << "an unobservable pair was accepted";
  } catch (const core::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("rank [C; CA; ...; CA^2] = 2"), std::string::npos) << e.what();
  }
}

// Checks the system (2.163), the observer (2.164)-(2.165), its Lyapunov equation (2.166) and gain (2.168).
TEST(WalcottZak, LmiSolutionSatisfiesTheConstraintAndBrokenVariantsAreCaught) {
  const Motor m;
  const auto d = estimators::design_walcott_zak({m.A, m.B, m.C, 0.5, 0.2});
  ASSERT_TRUE(d.hypothesis.holds) << d.hypothesis.detail;
  // (2.167) and the Lyapunov inequality, checked here on the returned matrices.
  EXPECT_LT((m.C.transpose() * d.F.transpose() - d.P * m.B).norm(), 1e-6 * (1 + d.P.norm()));
  const MatrixXd A0 = m.A - d.G * m.C;
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(-(A0.transpose() * d.P + d.P * A0)).eigenvalues().minCoeff(), 0.5);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(d.P).eigenvalues().minCoeff(), 0.99);
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_walcott_zak(motor(), kSeed, 8, 1.0, false);
  std::printf("%d of %d outside, worst %.3f; %s\n", good.violations, good.runs, good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.violations, 0);
  smcv_test::expect_not_vacuous(good.worst_ratio, 0.999, "Walcott-Zak's error envelope");
  const auto weak = analysis::check_walcott_zak(motor(), kSeed, 8, 0.3, false);
  const auto unmatched = analysis::check_walcott_zak(motor(), kSeed, 8, 1.0, true);
  std::printf("rho below xi_M: %d of %d; unmatched xi: %d of %d\n", weak.violations, weak.runs, unmatched.violations, unmatched.runs);
  EXPECT_GT(weak.violations, 0);
  EXPECT_GT(unmatched.violations, 0);
}

TEST(WalcottZak, InfeasibleLmiIsReportedWithTheSolverStatus) {
  // An unstable invariant zero of (A, B, C): no P, F with C^T F^T = P B and A0 stable exist.
  MatrixXd A(3, 3), B(3, 1), C(2, 3);
  A << 1, 0, 0, 0, -1, 0, 1, 1, -2;   // x1' = x1 (unstable), feeds x3
  B << 0, 0, 1;
  C << 0, 0, 1, 0, 1, 0;              // x1 enters y only through x3, whose derivative B drives: zero at +1
  const auto d = estimators::design_walcott_zak({A, B, C, 0.5, 0.2});
  std::printf("%s\n", d.hypothesis.detail.c_str());
  EXPECT_FALSE(d.hypothesis.holds);
  EXPECT_NE(d.hypothesis.detail.find("CSDP returned"), std::string::npos);
  EXPECT_THROW(estimators::WalcottZakObserver({A, B, C, 0.5, 0.2}), core::InvalidParameter);
}

// Checks the system (2.159)-(2.160), q <= p < n (2.169) and the zeros' condition (2.175).
TEST(EdwardsSpurgeon, ExistenceConditionsNameTheRankOrTheZero) {
  const Motor m;
  VectorXd poles(2);
  poles << -2, -3;
  MatrixXd load(3, 1);
  load << 0, 1, 0;   // a load torque: C M = 0, (2.173) fails
  const auto h = estimators::check({m.A, m.B, load, m.C, poles, VectorXd(), 1, 0});
  bool named = false;
  for (const auto& x : h) named |= x.id == "rank(CM) = q" && !x.holds && x.detail.find("rank(C M) = 0") != std::string::npos;
  EXPECT_TRUE(named);
  MatrixXd A(3, 3), M(3, 1), C(2, 3);
  A << 1, 0, 0, 0, -1, 0, 1, 1, -2;
  M << 0, 0, 1;
  C << 0, 0, 1, 0, 1, 0;
  bool zero = false;
  for (const auto& x : estimators::check({A, M, M, C, poles, VectorXd(), 1, 0}))
    zero |= x.id == "invariant zeros stable" && !x.holds && x.detail.find("{1") != std::string::npos;
  EXPECT_TRUE(zero);
}

// Checks the canonical form (2.176)-(2.177).
TEST(EdwardsSpurgeon, CanonicalFormHasTheStructureOf2176) {
  const Motor m;
  VectorXd poles(2);
  poles << -2, -3;
  const estimators::EdwardsSpurgeonObserver obs({m.A, m.B, m.B, m.C, poles, VectorXd(), 1, 0});
  const MatrixXd TM = obs.T() * m.B;
  EXPECT_LT(TM.topRows(1).norm(), 1e-12);   // T M = [0; M2c]
  EXPECT_LT(Eigen::EigenSolver<MatrixXd>(obs.A_bar().topLeftCorner(1, 1)).eigenvalues().real().maxCoeff(), 0);
  const MatrixXd CT = m.C * obs.T().inverse();
  EXPECT_LT(CT.leftCols(1).norm(), 1e-12);  // C T^-1 = [0 R^T]
}

// Checks the observer (2.170)-(2.172), its gain (2.179) and the reconstruction (2.180).
TEST(EdwardsSpurgeon, ReachesWithinItsBoundAndReconstructsTheFault) {
  std::printf("seed %llu\n", kSeed);
  const auto reach = analysis::check_edwards_spurgeon(motor(), kSeed, 8, 1.0);
  const auto fault = analysis::check_fault_reconstruction(motor(), kSeed, 8, 1.0);
  std::printf("reaching: %d of %d late, worst %.3f; %s\n", reach.violations, reach.runs, reach.worst_ratio, reach.note.c_str());
  std::printf("fault: %d of %d off, worst %.3f; %s\n", fault.violations, fault.runs, fault.worst_ratio, fault.note.c_str());
  EXPECT_EQ(reach.violations, 0);
  EXPECT_EQ(fault.violations, 0);
  smcv_test::expect_not_vacuous(reach.worst_ratio, 0.198, "Edwards-Spurgeon's reaching time");
  smcv_test::expect_not_vacuous(fault.worst_ratio, 0.440, "the fault reconstruction bound");
  const auto weak = analysis::check_edwards_spurgeon(motor(), kSeed, 8, 0.1);
  const auto weak_fault = analysis::check_fault_reconstruction(motor(), kSeed, 8, 0.4);
  std::printf("rho x 0.1: %d of %d late; rho x 0.4 for the fault: %d of %d off\n", weak.violations, weak.runs,
              weak_fault.violations, weak_fault.runs);
  EXPECT_GT(weak.violations, 0);
  EXPECT_GT(weak_fault.violations, 0);
}

// The three bounds by hand. A = [[-2, 0.5], [3, -1]], M = [0; 2], C = [0 1]: the output coordinates
// are x itself up to the sign of x1 (T = [N^T; C], N = +-e1), T M = [0; 2] needs no T_b, the single
// output no rotation (R = +-1) and p = q no L, so ||A_bar21|| = |a21| = 3, ||M2c|| = ||M|| = 2 and
// ||M2c^+|| = 1/2. The pole -4 gives (2.178) -8 P2 = -1: P2 = 1/8 = lambda_min(P2).
//   required_rho(sup ||e1|| 0.2, xi_M 0.5, eta 0.1) = (3 x 0.2 + 2 x 0.5) / 2 + 0.1 = 0.9;
//   reaching_time_bound(e_y0 = 0.3, eta 0.1) = sqrt(0.3^2 / 8) / (0.1 x 2 x sqrt(1/8)) = 1.5;
//   reconstruction_bound(xi_M 0.5, ||e1|| 0.1), rho 1, delta 0.01: r = 2 x 0.5 / (1 x 2) = 0.5,
//   s_max = 0.01 x 0.5 / (1 - 0.5) = 0.01, 1/2 (4 x 0.01 / (1/8) + 3 x 0.1) = 0.31; with rho 0.5, r = 1:
//   no bound (the injection cannot dominate the fault).
// Two outputs (P2 = diag(1/4, 1/10) from the poles -2, -5, ||M|| = 2): the reaching time from
// e_y0 = (0.3, 0.4) is sqrt(0.09 / 4 + 0.16 / 10) / (0.1 x 2 x sqrt(0.1)) = 3.1024184.
TEST(EdwardsSpurgeon, BoundsByHand) {
  MatrixXd A(2, 2), M(2, 1), C(1, 2);
  A << -2, 0.5, 3, -1;
  M << 0, 2;
  C << 0, 1;
  VectorXd pole(1), e0(1);
  pole << -4;
  e0 << 0.3;
  const estimators::EdwardsSpurgeonObserver obs({A, M, M, C, pole, VectorXd(), 1, 0.01});
  EXPECT_NEAR(obs.required_rho(0.2, 0.5, 0.1), 0.9, 1e-12);
  EXPECT_NEAR(obs.reaching_time_bound(e0, 0.1), 1.5, 1e-12);
  EXPECT_NEAR(obs.reconstruction_bound(0.5, 0.1), 0.31, 1e-12);
  const estimators::EdwardsSpurgeonObserver weak({A, M, M, C, pole, VectorXd(), 0.5, 0.01});
  EXPECT_EQ(weak.reconstruction_bound(0.5, 0.1), HUGE_VAL);

  MatrixXd A3(3, 3), M3(3, 1), C3(2, 3);
  A3 << -1, 0.2, 0.1, 0.3, -2, 0.4, 0.5, 0.6, -3;
  M3 << 0, 0, 2;
  C3 << 0, 1, 0, 0, 0, 1;
  VectorXd poles(2), e3(2);
  poles << -2, -5;
  e3 << 0.3, 0.4;
  const estimators::EdwardsSpurgeonObserver two({A3, M3, M3, C3, poles, VectorXd(), 1, 0});
  EXPECT_NEAR(two.reaching_time_bound(e3, 0.1), 3.1024184114977, 1e-11);
}

// Checks the triangular form (2.200)-(2.201) and the step-by-step observer (2.202)-(2.205).
// Checks the differentiator as the observer of a companion-form system (2.181)-(2.184): on seeded Van der Pol
// oscillators z converges to (x1, x1', x1'') with the orders 3, 2, 1 in tau; with L a hundredth of the bound on
// |f'| it does not.
TEST(LevantDifferentiator, ObservesACompanionFormSystemAndAnUndersizedLIsCaught) {
  // L by hand, mu = 1, a = 0.5, w = 2 on |x1| <= 2.5, |x2| <= 4.5: |f| <= 5.25 x 4.5 + 2.5 + 0.5 = 26.625, |f'| <=
  // 2 x 2.5 x 4.5^2 + 5.25 x 26.625 + 4.5 + 0.5 x 2 = 101.25 + 139.78125 + 5.5 = 246.53125.
  EXPECT_NEAR(analysis::van_der_pol_lipschitz(1, 0.5, 2, 2.5, 4.5), 246.53125, 1e-12);
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_companion_observer(kSeed, 4, 1.0);
  std::printf("%d of %d off, worst %.3f; %s\n", good.violations, good.runs, good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.runs, 4);
  EXPECT_EQ(good.violations, 0);
  const auto weak = analysis::check_companion_observer(kSeed, 4, 0.01);
  std::printf("L x 0.01: %d of %d off; %s\n", weak.violations, weak.runs, weak.note.c_str());
  EXPECT_GT(weak.violations, 0);
}

TEST(BarbotObserver, StagesConvergeAndAWeakFirstStageIsCaught) {
  std::printf("seed %llu\n", kSeed);
  const auto good = analysis::check_barbot(kSeed, 8, 1.0);
  std::printf("%d of %d, worst %.3f; %s\n", good.violations, good.runs, good.worst_ratio, good.note.c_str());
  EXPECT_EQ(good.violations, 0);
  smcv_test::expect_not_vacuous(good.worst_ratio, 0.501, "Barbot's stage bands");
  const auto weak = analysis::check_barbot(kSeed, 8, 0.02);
  std::printf("lambda x 0.02: %d of %d\n", weak.violations, weak.runs);
  EXPECT_GT(weak.violations, 0);
  EXPECT_THROW(estimators::BarbotObserver({2, {1, 1}, 0}, [](int, const estimators::TriangularState&, double) { return 0.0; }),
               core::InvalidParameter);
  EXPECT_THROW(estimators::BarbotObserver({1, {1}, 0.01}, [](int, const estimators::TriangularState&, double) { return 0.0; }),
               core::InvalidParameter);
}

TEST(SlidingObservers, StepsDoNotAllocate) {
  const Motor m;
  Eigen::VectorXcd up(1);
  up(0) = -3;
  estimators::UtkinObserver utkin({m.A, m.B, m.C, up, 5});
  estimators::WalcottZakObserver wz({m.A, m.B, m.C, 0.5, 0.2});
  VectorXd poles(2);
  poles << -2, -3;
  estimators::EdwardsSpurgeonObserver es({m.A, m.B, m.B, m.C, poles, VectorXd(), 2, 0.01});
  estimators::LevantDifferentiator lev({5, 1, estimators::levant_2003_lambdas(), estimators::DifferentiatorForm::non_recursive,
                                        numerics::Discretization::implicit});
  estimators::BarbotObserver barbot({2, {40, 20}, 0.01}, [](int i, const estimators::TriangularState& z, double u) {
    return i == 0 ? 0.0 : (1 - z[0] * z[0]) * z[1] - z[0] + u;
  });
  VectorXd u(1), y(2);
  u << 1;
  y << 0.3, -0.2;
  const smcv_test::AllocationCounter news;
  for (int k = 0; k < 100; ++k) {
    utkin.step(u, y, 1e-3);
    wz.step(u, y, 1e-3);
    es.step(u, y, 1e-3);
    lev.step(std::sin(0.01 * k), 0.01);
    barbot.step(std::sin(0.01 * k), 0.5, 1e-3);
  }
  EXPECT_EQ(news.count(), 0);
}
