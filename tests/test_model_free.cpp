// Chapter 4, Section 4.1: the three-tank plant (4.43)-(4.50), the local linear model and its
// state-space form (4.5), (4.19)-(4.21), its Kalman-filter identification (4.10)-(4.15) and the
// min-norm least-squares controller (4.22)-(4.28), each against an independent reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "controllers/model_free/min_ls.hpp"
#include "controllers/model_free/predictive.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"
#include "estimators/narx/narx_identifier.hpp"
#include "plants/three_tank.hpp"
#include "numerics/ipopt_problem.hpp"
#include "tests/allocation_counter.hpp"
#include "tests/sample_size.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 20261214;

plants::ThreeTankParams table41() {   // Table 4.1
  return {0.0154, 5e-5, 0.6, 1e-4, 0.22, 0.28, 0.27};
}

const plants::NarxShape kThreeTank{3, 2, 2, 2};   // Section 4.1.3: all levels, two pumps, ny = nu = 2

MatrixXd random_matrix(core::Rng& rng, int rows, int cols, double scale) {
  MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = scale * core::uniform(rng, -1, 1);
  return M;
}

VectorXd random_vector(core::Rng& rng, int n, double scale) { return random_matrix(rng, n, 1, scale); }

}  // namespace

TEST(ThreeTank, RatesMatchAHandComputedStateAndConserveWater) {
  const auto p = table41();
  EXPECT_TRUE(core::all_hold(plants::check(p)));
  EXPECT_FALSE(core::all_hold(plants::check(plants::ThreeTankParams{})));   // no thesis defaults
  const core::Vec3 h(0.3, 0.1, 0.2);
  const core::Vec2 Q(1e-4, 5e-5);
  const core::Vec3 d = plants::three_tank_rates(p, h, Q);
  // (4.43)-(4.49) evaluated by hand (Python, double precision) for this state.
  EXPECT_NEAR(d(0), 0.0032874436974228843, 1e-16);
  EXPECT_NEAR(d(1), 0.0032012755161171602, 1e-16);
  EXPECT_NEAR(d(2), -0.00022738865318043048, 1e-17);
  // Mass balance: the connections cancel, SA sum h' = Q1 + Q2 - Q10 - Q20.
  const double out = 0.28 * 5e-5 * (std::sqrt(2 * 9.81 * 0.3) + std::sqrt(2 * 9.81 * 0.1));
  EXPECT_NEAR(p.SA * d.sum(), Q.sum() - out, 1e-18);
  // (4.50): inflows clamped to [0, Qmax] before the Euler step.
  EXPECT_EQ(plants::limit_inflows(p, core::Vec2(-1, 1)), core::Vec2(0, p.Q_max));
  const core::Vec3 next = plants::three_tank_step(p, h, core::Vec2(2e-4, -1), 1.0);
  EXPECT_NEAR(next(0), h(0) + plants::three_tank_rates(p, h, core::Vec2(1e-4, 0))(0), 1e-15);
}

TEST(Narx, DimensionsFollowTheExamples) {
  EXPECT_EQ(kThreeTank.n(), 11);
  EXPECT_EQ(kThreeTank.weights(), 33);                          // zeta_0 = 1 in R^33 (Section 4.1.3)
  EXPECT_EQ((plants::NarxShape{2, 1, 3, 2}.weights()), 18);  // zeta_0 = 1 in R^18 (Section 4.2.3)
  EXPECT_FALSE(core::all_hold(plants::check(plants::NarxShape{3, 2, 2, 1})));   // nu >= 2 (4.1)
  EXPECT_FALSE(core::all_hold(plants::check(plants::NarxShape{0, 2, 2, 2})));
}

// Checks the local model (4.2)-(4.4), (4.6)-(4.8) and its data (4.16).
TEST(Narx, RegressorAndStateSpaceReproduceTheOneStepPrediction) {
  core::Rng rng = core::make_rng(kSeed, 1);
  for (const plants::NarxShape s : {kThreeTank, plants::NarxShape{2, 1, 3, 2}, plants::NarxShape{1, 3, 1, 4}}) {
    const MatrixXd Z = random_matrix(rng, s.r, s.n(), 0.3);
    plants::NarxRegressor h(s);
    h.reset(random_vector(rng, s.r, 1), random_vector(rng, s.m, 1));
    for (int k = 0; k < 3; ++k) h.advance(random_vector(rng, s.r, 1), random_vector(rng, s.m, 1));
    const auto ss = plants::narx_state_space(s, Z);
    VectorXd x = plants::narx_state(h, Z.col(s.n() - 1));
    VectorXd p(s.n());
    for (int k = 0; k < 5; ++k) {
      const VectorXd u = random_vector(rng, s.m, 1);
      h.regressor(u, p);
      // p_k = [y_k .. y_{k-ny+1}, u_k .. u_{k-nu+1}, 1] (4.5), by its blocks.
      EXPECT_EQ(p.head(s.r), h.outputs().head(s.r));
      EXPECT_EQ(p.segment(s.r * s.ny, s.m), u);
      EXPECT_EQ(p(s.n() - 1), 1.0);
      const VectorXd y_direct = Z * p;                     // (4.18)
      x = ss.A * x + ss.B * u;                             // (4.20)
      const VectorXd y_ss = ss.C * x;                      // (4.21)
      EXPECT_LT((y_direct - y_ss).norm(), 1e-12 * (1 + y_direct.norm())) << "shape r=" << s.r << " step " << k;
      h.advance(y_direct, u);
      EXPECT_LT((plants::narx_state(h, Z.col(s.n() - 1)) - x).norm(), 1e-12 * (1 + x.norm()));
    }
  }
}

// With alpha = 0 the filter is recursive least squares with the prior (zeta_0, P_0): after K updates it
// equals the batch solution of (4.17), (I/p0 + sum H^T H / beta)^-1 (zeta0 / p0 + sum H^T y / beta),
// written here with H = p^T kron I_r formed explicitly.
// Checks the identifier's Kalman filter (4.9).
TEST(NarxIdentifier, EqualsTheBatchWeightedLeastSquaresSolution) {
  core::Rng rng = core::make_rng(kSeed, 2);
  const plants::NarxShape s{2, 1, 2, 2};
  const estimators::NarxKalmanParams kp{0.0, 0.01, 100.0, 1.0};
  estimators::NarxIdentifier id(s, kp);
  const int N = s.weights();
  MatrixXd info = MatrixXd::Identity(N, N) / kp.p0;
  VectorXd rhs = VectorXd::Constant(N, kp.zeta0) / kp.p0;
  for (int k = 0; k < 60; ++k) {
    const VectorXd p = random_vector(rng, s.n(), 1), y = random_vector(rng, s.r, 1);
    MatrixXd H = MatrixXd::Zero(s.r, N);   // p^T kron I_r (4.15)
    for (int j = 0; j < s.n(); ++j) H.middleCols(j * s.r, s.r) = p(j) * MatrixXd::Identity(s.r, s.r);
    info += H.transpose() * H / kp.beta;
    rhs += H.transpose() * y / kp.beta;
    id.update(p, y);
  }
  const VectorXd batch = info.ldlt().solve(rhs);
  EXPECT_LT((id.weights() - batch).norm(), 1e-8 * batch.norm()) << (id.weights() - batch).transpose();
  EXPECT_TRUE(id.health().ok);
  EXPECT_LT((id.covariance() - info.inverse()).norm(), 1e-8 * info.inverse().norm());
}

// The identifier runs the n x n recursion on Pi (P = Pi kron I_r). The reference is the general Kalman
// recursion (4.10)-(4.14) on the r n x r n covariance with H = p^T kron I_r formed and S inverted as a
// matrix, in long double (64-bit mantissa) and, beside it, in double, over 3000 updates. With p0 = 100 the
// structured and the general form agree to round-off (1e-11); with Section 4.1.3's p0 = 1e10 both carry the
// cancellation of the first updates (P - K H P at 1e10), and the structured one is at least as close to
// the long double reference as the general one in double. A structure that dropped the beta g g^T term
// of the Joseph form is told apart.
template <class T>
struct GeneralNarxKalman {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  Mat P;
  Vec zeta;
  void update(const estimators::NarxKalmanParams& kp, int r, const VectorXd& p, const VectorXd& y, bool joseph_term = true) {
    const int N = static_cast<int>(zeta.size());
    Mat H = Mat::Zero(r, N);   // p^T kron I_r (4.15)
    for (int j = 0; j < p.size(); ++j) H.middleCols(j * r, r) = T(p(j)) * Mat::Identity(r, r);
    P.diagonal().array() += T(kp.alpha);                                             // (4.11)
    const Mat S = H * P * H.transpose() + T(kp.beta) * Mat::Identity(r, r);           // (4.13)
    const Mat K = P * H.transpose() * S.inverse();
    const Mat IKH = Mat::Identity(N, N) - K * H;
    Mat next = IKH * P * IKH.transpose();                                             // (4.14)
    if (joseph_term) next += T(kp.beta) * K * K.transpose();
    P = T(0.5) * (next + next.transpose());
    zeta += K * (y.cast<T>() - H * zeta);                                              // (4.12)
  }
};

double kronecker_against_general(double p0, bool print) {
  core::Rng rng = core::make_rng(kSeed, 5);
  const estimators::NarxKalmanParams kp{0.001, 0.01, p0, 1.0};
  estimators::NarxIdentifier id(kThreeTank, kp);
  const int N = kThreeTank.weights(), r = kThreeTank.r;
  GeneralNarxKalman<long double> exact{kp.p0 * GeneralNarxKalman<long double>::Mat::Identity(N, N),
                                       GeneralNarxKalman<long double>::Vec::Constant(N, kp.zeta0)};
  GeneralNarxKalman<double> general{kp.p0 * MatrixXd::Identity(N, N), VectorXd::Constant(N, kp.zeta0)};
  GeneralNarxKalman<double> broken = general;
  const MatrixXd Z = random_matrix(rng, r, kThreeTank.n(), 0.3);
  double structured_err = 0, general_err = 0, broken_err = 0;
  for (int k = 0; k < 3000; ++k) {
    VectorXd p = random_vector(rng, kThreeTank.n(), 1);
    p(kThreeTank.n() - 1) = 1;
    const VectorXd y = Z * p + random_vector(rng, r, 0.01);
    exact.update(kp, r, p, y);
    general.update(kp, r, p, y);
    broken.update(kp, r, p, y, false);
    id.update(p, y);
    const VectorXd ze = exact.zeta.cast<double>();
    const MatrixXd Pe = exact.P.cast<double>();
    auto rel = [&](const VectorXd& z, const MatrixXd& P) {
      return std::max((z - ze).norm() / ze.norm(), (P - Pe).norm() / Pe.norm());
    };
    structured_err = std::max(structured_err, rel(id.weights(), id.covariance()));
    general_err = std::max(general_err, rel(general.zeta, general.P));
    broken_err = std::max(broken_err, rel(broken.zeta, broken.P));
  }
  if (print)
    std::printf("seed %llu, p0 = %g: 3000 updates, worst relative difference from the long double general form: "
                "structured %.3g, general in double %.3g, without beta g g^T %.3g\n", kSeed, p0, structured_err, general_err,
                broken_err);
  EXPECT_GT(broken_err, 1e-3) << "p0 = " << p0;
  EXPECT_TRUE(id.health().ok);
  EXPECT_LE(structured_err, std::max(general_err, 1e-12)) << "p0 = " << p0;
  return structured_err;
}

TEST(NarxIdentifier, TheKroneckerRecursionEqualsTheGeneralOne) {
  EXPECT_LT(kronecker_against_general(100, true), 1e-11);
  kronecker_against_general(1e10, true);   // Section 4.1.3's prior
}

TEST(NarxIdentifier, LearnsANoiseFreeLinearSystemAndReportsItsWeightChange) {
  core::Rng rng = core::make_rng(kSeed, 3);
  const MatrixXd Z_true = random_matrix(rng, kThreeTank.r, kThreeTank.n(), 0.2);
  estimators::NarxIdentifier id(kThreeTank, {0.0, 0.01, 1e10, 1.0});   // P_0, zeta_0 of Section 4.1.3
  plants::NarxRegressor h(kThreeTank);
  h.reset(VectorXd::Zero(3), VectorXd::Zero(2));
  VectorXd p(kThreeTank.n()), y(3);
  double last_change = 0;
  for (int k = 0; k < 400; ++k) {
    const VectorXd u = random_vector(rng, 2, 1);
    h.regressor(u, p);
    y = Z_true * p;
    y = y.cwiseMax(-10).cwiseMin(10);   // keep the data bounded whatever Z_true's poles
    id.update(p, y);
    h.advance(y, u);
    last_change = id.weight_change();
  }
  EXPECT_LT((id.Z() - Z_true).norm(), 1e-6 * Z_true.norm());
  EXPECT_LT(last_change, 1e-6);   // ||Delta Z_k|| (4.54) dies out once the weights are learnt
}

// The covariance stays symmetric positive definite over 10^6 updates (Section 4.1.3's alpha, beta,
// P_0, on noisy data of a random linear system).
TEST(NarxIdentifier, CovarianceStaysPositiveDefiniteOverAMillionUpdates) {
  core::Rng rng = core::make_rng(kSeed, 4);
  estimators::NarxIdentifier id(kThreeTank, {0.001, 0.01, 1e10, 1.0});
  const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.3);
  // A pool of 4096 data pairs, drawn once and cycled, so that the test times the filter, not the draws.
  std::vector<VectorXd> ps, ys;
  for (int i = 0; i < 4096; ++i) {
    ps.push_back(random_vector(rng, kThreeTank.n(), 1));
    ps.back()(kThreeTank.n() - 1) = 1;
    ys.push_back(Z * ps.back() + random_vector(rng, 3, 0.01));
  }
  int checks = 0;
  for (long k = 1; k <= 1000000; ++k) {
    id.update(ps[k % 4096], ys[k % 4096]);
    if (k % 100000 == 0) {
      const auto& P = id.covariance();
      ASSERT_EQ((P - P.transpose()).norm(), 0.0) << "update " << k;
      Eigen::SelfAdjointEigenSolver<MatrixXd> eig(P);
      ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0) << "update " << k;
      ++checks;
    }
  }
  EXPECT_EQ(checks, 10);
  EXPECT_TRUE(id.health().ok) << id.health().what;
  EXPECT_TRUE(id.weights().allFinite());
  std::printf("seed %llu: 1e6 updates, health ok, |Z - Z_true| = %.3g\n", kSeed, (id.Z() - Z).norm());
}

// A lost definiteness or non-finite data is reported, never a NaN in the weights.
TEST(NarxIdentifier, ReportsBadDataInsteadOfPropagatingIt) {
  estimators::NarxIdentifier nan_data(kThreeTank, {0.001, 0.01, 1e10, 1.0});
  VectorXd p = VectorXd::Ones(kThreeTank.n()), y = VectorXd::Zero(3);
  y(1) = std::nan("");
  nan_data.update(p, y);
  EXPECT_FALSE(nan_data.health().ok);
  EXPECT_TRUE(nan_data.weights().allFinite());
  estimators::NarxIdentifier overflow(kThreeTank, {0.001, 0.01, 1e10, 1.0});
  p = VectorXd::Constant(kThreeTank.n(), 1e160);   // H P H^T overflows
  overflow.update(p, VectorXd::Ones(3));
  EXPECT_FALSE(overflow.health().ok);
  EXPECT_TRUE(overflow.weights().allFinite());
  EXPECT_TRUE(overflow.covariance().allFinite());
  EXPECT_THROW(estimators::NarxIdentifier(kThreeTank, {0.001, 0.0, 1e10, 1.0}), core::InvalidParameter);   // R = 0
  EXPECT_THROW(estimators::NarxIdentifier(kThreeTank, {-1.0, 0.01, 1e10, 1.0}), core::InvalidParameter);
  EXPECT_THROW(estimators::NarxIdentifier(kThreeTank, estimators::NarxKalmanParams{}), core::InvalidParameter);
}

TEST(MinLs, IsTheMinimumNormLeastSquaresSolution) {
  core::Rng rng = core::make_rng(kSeed, 5);
  const plants::NarxShape s{3, 3, 1, 2};
  plants::NarxRegressor h(s);
  h.reset(random_vector(rng, 3, 1), random_vector(rng, 3, 1));
  const MatrixXd L = (MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();   // z = (y1, y2) (4.22)
  controllers::MinLsController ctrl(s, {L, 1e-10});
  for (int rank : {2, 1, 0}) {
    MatrixXd Z = random_matrix(rng, 3, s.n(), 1);
    // N (columns r ny .. r ny + m - 1) with rank `rank` after L.
    const MatrixXd N = random_matrix(rng, 3, rank, 1) * random_matrix(rng, rank, 3, 1);
    Z.middleCols(s.r * s.ny, s.m) = rank == 0 ? MatrixXd::Zero(3, 3) : N;
    const VectorXd z_ref = random_vector(rng, 2, 1);
    const VectorXd u = ctrl.step(Z, h, z_ref);
    EXPECT_EQ(ctrl.rank(), rank);
    // Reference: the pseudo-inverse from a complete orthogonal decomposition (not an SVD).
    VectorXd p0(s.n());
    h.regressor(VectorXd::Zero(3), p0);
    const VectorXd c = z_ref - L * Z * p0;                                       // (4.24)
    const MatrixXd LN = L * Z.middleCols(s.r * s.ny, s.m);
    const VectorXd reference = rank == 0 ? VectorXd::Zero(3) : VectorXd(LN.completeOrthogonalDecomposition().pseudoInverse() * c);
    EXPECT_LT((u - reference).norm(), 1e-9 * (1 + reference.norm())) << "rank " << rank;
  }
  EXPECT_THROW(controllers::MinLsController(s, {L, 0.0}), core::InvalidParameter);
  EXPECT_THROW(controllers::MinLsController(s, {MatrixXd::Identity(2, 2), 1e-10}), core::InvalidParameter);
}

TEST(ModelFree, IdentifierUpdateAndMinLsStepDoNotAllocate) {
  core::Rng rng = core::make_rng(kSeed, 6);
  estimators::NarxIdentifier id(kThreeTank, {0.001, 0.01, 1e10, 1.0});
  plants::NarxRegressor h(kThreeTank);
  h.reset(VectorXd::Zero(3), VectorXd::Zero(2));
  const MatrixXd L = (MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  controllers::MinLsController ctrl(kThreeTank, {L, 1e-10});
  VectorXd p(kThreeTank.n()), y = VectorXd::Zero(3), u = VectorXd::Zero(2);
  const VectorXd z_ref = VectorXd::Constant(2, 0.1);
  const VectorXd y_next = random_vector(rng, 3, 1);
  const smcv_test::AllocationCounter news;
  for (int k = 0; k < 10; ++k) {
    h.regressor(u, p);
    id.update(p, y_next);
    h.advance(y_next, u);
    u = ctrl.step(id.Z(), h, z_ref);
  }
  EXPECT_EQ(news.count(), 0);
}

namespace {

controllers::PredictiveParams small_pc(int np, int nc, controllers::QpAlgorithm algorithm, double u_lim) {
  controllers::PredictiveParams pc;
  pc.np = np;
  pc.nc = nc;
  pc.L = (MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  pc.Q_cont = MatrixXd::Identity(2, 2);
  pc.R_cont = 0.1 * MatrixXd::Identity(2, 2);
  pc.u_min = VectorXd::Constant(2, -u_lim);
  pc.u_max = VectorXd::Constant(2, u_lim);
  pc.fallback_u = VectorXd::Zero(2);
  pc.algorithm = algorithm;
  pc.tolerance = 1e-10;
  return pc;
}

}  // namespace

// (4.38) with move blocking (4.42) against the model run forward: e_{k+i} = L y_{k+i} - z_ref with
// y_{k+i+1} = Z p_{k+i} and the input held after the control horizon; the same for the constrained
// outputs F y_{k+i} of (B.2).
TEST(Predictive, ErrorPredictionMatchesTheModelRunForward) {
  core::Rng rng = core::make_rng(kSeed, 7);
  const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
  plants::NarxRegressor h(kThreeTank);
  h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  h.advance(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  const VectorXd z_ref = random_vector(rng, 2, 1);
  for (int nc : {3, 7}) {
    auto pc = small_pc(8, nc, controllers::QpAlgorithm::kDenseIpm, 10);
    pc.F = (MatrixXd(2, 3) << 0, 0, 1, 1, -1, 0).finished();   // h3 and h1 - h2
    pc.f_max = VectorXd::Constant(2, 0.5);
    pc.slack_weight = 1;
    controllers::PredictiveController ctrl(kThreeTank, pc);
    ctrl.step(Z, h, z_ref);
    ASSERT_TRUE(ctrl.soft_constraints_active());
    const VectorXd useq = random_vector(rng, 2 * nc, 1);
    const VectorXd e = ctrl.prediction_free() * ctrl.augmented_state() + ctrl.prediction_forced() * useq;
    const VectorXd f = ctrl.constraint_free() * ctrl.augmented_state() + ctrl.constraint_forced() * useq;
    plants::NarxRegressor sim = h;
    VectorXd p(kThreeTank.n());
    const MatrixXd L = small_pc(8, nc, controllers::QpAlgorithm::kDenseIpm, 10).L;
    for (int i = 0; i < 8; ++i) {
      const VectorXd expected = L * sim.outputs().head(3) - z_ref;
      EXPECT_LT((e.segment(2 * i, 2) - expected).norm(), 1e-10 * (1 + expected.norm())) << "nc " << nc << " i " << i;
      const VectorXd constrained = pc.F * sim.outputs().head(3);
      EXPECT_LT((f.segment(2 * i, 2) - constrained).norm(), 1e-10 * (1 + constrained.norm())) << "nc " << nc;
      const VectorXd u = useq.segment(2 * std::min(i, nc - 1), 2);
      sim.regressor(u, p);
      const VectorXd y = Z * p;
      sim.advance(y, u);
    }
  }
}

// The QP (4.40) against the cost it stands for, computed without the stacked matrices: for a move-blocked
// input sequence u (4.42), J(u) = 1/2 sum_i e_{k+i}^T Q e_{k+i} + 1/2 sum_c u_c^T R u_c with e_{k+i} = L y_{k+i}
// - z_ref from the model run forward (i = 0 .. np-1), so J(u) - J(0) = 1/2 u^T G u + d^T u for every u.
// Tolerance 1e-9 relative (sums of ~100 products of order 1). Broken: the same identity with R counted
// once per predicted step instead of once per move block fails.
// Checks the prediction (4.30)-(4.34), the cost (4.37) and its QP (4.39).
TEST(Predictive, TheQpIsTheCostOfTheModelRunForward) {
  core::Rng rng = core::make_rng(kSeed, 11);
  const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
  plants::NarxRegressor h(kThreeTank);
  h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  h.advance(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  const VectorXd z_ref = random_vector(rng, 2, 1);
  for (int nc : {2, 5}) {
    constexpr int kNp = 7;
    const auto pc = small_pc(kNp, nc, controllers::QpAlgorithm::kDenseIpm, 10);
    controllers::PredictiveController ctrl(kThreeTank, pc);
    ctrl.step(Z, h, z_ref);
    auto cost = [&](const VectorXd& useq, bool r_per_step) {
      plants::NarxRegressor sim = h;
      VectorXd p(kThreeTank.n());
      double J = 0;
      for (int i = 0; i < kNp; ++i) {
        const VectorXd e = pc.L * sim.outputs().head(3) - z_ref;
        J += 0.5 * e.dot(pc.Q_cont * e);
        const VectorXd u = useq.segment(2 * std::min(i, nc - 1), 2);
        if (r_per_step || i < nc) J += 0.5 * u.dot(pc.R_cont * u);
        sim.regressor(u, p);
        sim.advance(Z * p, u);
      }
      return J;
    };
    double worst = 0, broken = 0;
    for (int t = 0; t < 20; ++t) {
      const VectorXd u = random_vector(rng, 2 * nc, 1);
      const double qp = 0.5 * u.dot(ctrl.G() * u) + ctrl.d().dot(u);
      const double scale = 1 + std::abs(qp);
      worst = std::max(worst, std::abs(cost(u, false) - cost(VectorXd::Zero(2 * nc), false) - qp) / scale);
      broken = std::max(broken, std::abs(cost(u, true) - cost(VectorXd::Zero(2 * nc), true) - qp) / scale);
    }
    std::printf("nc %d: |J(u) - J(0) - (u^T G u / 2 + d^T u)| / (1 + |.|) <= %.3g; R per step: %.3g\n", nc, worst, broken);
    EXPECT_LT(worst, 1e-9) << "nc " << nc;
    EXPECT_GT(broken, 1e-3) << "nc " << nc;
  }
}

// Each ALGLIB algorithm's solution meets the KKT conditions of the box-constrained QP (4.40)-(4.41),
// checked here from G and d; with inactive limits it is -G^-1 d.
// Checks the input constraint (4.35) as a box.
TEST(Predictive, SolutionsMeetTheKktConditionsOfTheBoxQp) {
  core::Rng rng = core::make_rng(kSeed, 8);
  const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
  plants::NarxRegressor h(kThreeTank);
  h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  const VectorXd z_ref = random_vector(rng, 2, 2);
  for (auto algorithm : {controllers::QpAlgorithm::kQuickQp, controllers::QpAlgorithm::kBleic,
                         controllers::QpAlgorithm::kDenseAul, controllers::QpAlgorithm::kDenseIpm}) {
    for (double limit : {1e6, 0.05}) {
      controllers::PredictiveController ctrl(kThreeTank, small_pc(10, 9, algorithm, limit));
      ctrl.step(Z, h, z_ref);
      ASSERT_TRUE(ctrl.status().ok) << controllers::to_string(algorithm) << ": " << ctrl.status().what;
      const VectorXd& u = ctrl.solution();
      const VectorXd g = ctrl.G() * u + ctrl.d();
      const double tol = 1e-5 * (1 + ctrl.d().cwiseAbs().maxCoeff());
      int active = 0;
      for (int i = 0; i < u.size(); ++i) {
        EXPECT_GE(u(i), -limit - 1e-12);
        EXPECT_LE(u(i), limit + 1e-12);
        if (u(i) <= -limit + 1e-9) {
          ++active;
          EXPECT_GE(g(i), -tol) << controllers::to_string(algorithm);
        } else if (u(i) >= limit - 1e-9) {
          ++active;
          EXPECT_LE(g(i), tol) << controllers::to_string(algorithm);
        } else {
          EXPECT_LE(std::abs(g(i)), tol) << controllers::to_string(algorithm) << " limit " << limit << " i " << i;
        }
      }
      if (limit > 1e5) {
        EXPECT_EQ(active, 0);
        const VectorXd free = -ctrl.G().ldlt().solve(ctrl.d());
        EXPECT_LT((u - free).norm(), 1e-6 * (1 + free.norm())) << controllers::to_string(algorithm);
      } else {
        EXPECT_GT(active, 0) << "the tight limits should bind";
      }
    }
  }
}

// Soft output constraints (B.3)-(B.7) on h3 with a bound that the unconstrained optimum violates: every
// slack is the violation it covers, nu_i = max(0, (A_c u - b_c)_i) (up to an objective excess
// w (nu_i^2 - max(0, .)^2) / 2 <= 1e-8: interior-point slacks stop at 1e-5 for w = 1), the input limits hold, and the largest
// predicted violation falls as w grows (it is the price (B.4) puts on it). A controller that ignored the
// constraint rows would keep the unconstrained violation for every w.
TEST(Predictive, SlacksAreTheViolationsAndShrinkWithTheirWeight) {
  core::Rng rng = core::make_rng(kSeed, 10);
  const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
  plants::NarxRegressor h(kThreeTank);
  h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
  const VectorXd z_ref = random_vector(rng, 2, 2);
  auto violation = [&](const controllers::PredictiveController& c, const VectorXd& f_max) -> VectorXd {
    const VectorXd f = c.constraint_free() * c.augmented_state() + c.constraint_forced() * c.solution();
    return (f.array() - f_max(0)).matrix();
  };
  // The unconstrained optimum's largest predicted h3 over i >= 1 sets the bound: 0.05 below it (row 0, the
  // current output, is not moved by the input).
  auto pc = small_pc(10, 9, controllers::QpAlgorithm::kBleic, 5);
  pc.F = (MatrixXd(1, 3) << 0, 0, 1).finished();
  pc.f_max = VectorXd::Constant(1, 1e6);
  pc.slack_weight = 1;
  controllers::PredictiveController free_ctrl(kThreeTank, pc);
  free_ctrl.step(Z, h, z_ref);
  const double top = violation(free_ctrl, VectorXd::Zero(1)).tail(9).maxCoeff();
  pc.f_max(0) = top - 0.05;
  double previous = 0.05 + 1e-9;
  for (auto algorithm : {controllers::QpAlgorithm::kBleic, controllers::QpAlgorithm::kDenseIpm}) {
    previous = 0.05 + 1e-9;
    for (double w : {1e-3, 1.0, 1e3}) {
      pc.slack_weight = w;
      pc.algorithm = algorithm;
      controllers::PredictiveController ctrl(kThreeTank, pc);
      ctrl.step(Z, h, z_ref);
      ASSERT_TRUE(ctrl.status().ok) << ctrl.status().what;
      const VectorXd v = violation(ctrl, pc.f_max);
      ASSERT_EQ(ctrl.slacks().size(), v.size());
      for (int i = 0; i < v.size(); ++i) {
        EXPECT_GE(ctrl.slacks()(i), 0);
        const double nu = ctrl.slacks()(i), needed = std::max(0.0, v(i));
        EXPECT_GE(nu, needed - 1e-9) << "w " << w << " row " << i;                                  // (B.3)
        EXPECT_LE(0.5 * w * (nu * nu - needed * needed), 1e-8) << "w " << w << " row " << i;        // no excess

      }
      EXPECT_LE(ctrl.solution().cwiseAbs().maxCoeff(), 5 + 1e-12);
      EXPECT_LT(v.tail(9).maxCoeff(), previous) << controllers::to_string(algorithm) << " w " << w;
      previous = v.tail(9).maxCoeff();
    }
    EXPECT_LT(previous, 1e-3) << "w = 1e3 nearly enforces the constraint";
  }
  // w = 0: (B.4) does not see the constraint, the controller solves the unconstrained QP.
  pc.slack_weight = 0;
  controllers::PredictiveController off(kThreeTank, pc);
  off.step(Z, h, z_ref);
  EXPECT_FALSE(off.soft_constraints_active());
  EXPECT_LT((off.solution() - free_ctrl.solution()).norm(), 1e-6 * (1 + free_ctrl.solution().norm()));
}

TEST(Predictive, BadParametersAndAFailedSolve) {
  using controllers::QpAlgorithm;
  auto rejected = [](controllers::PredictiveParams pc) {
    EXPECT_THROW(controllers::PredictiveController(kThreeTank, pc), core::InvalidParameter);
  };
  rejected(small_pc(5, 5, QpAlgorithm::kDenseIpm, 1));   // nc >= np
  rejected(small_pc(5, 0, QpAlgorithm::kDenseIpm, 1));   // nc < 1
  auto pc = small_pc(5, 4, QpAlgorithm::kDenseIpm, 1);
  pc.R_cont(0, 0) = 0;
  rejected(pc);                                          // R not positive definite
  pc = small_pc(5, 4, QpAlgorithm::kDenseIpm, 1);
  pc.u_min(1) = 2;
  rejected(pc);                                          // low > high
  pc = small_pc(5, 4, QpAlgorithm::kDenseIpm, 1);
  pc.fallback_u(0) = 5;
  rejected(pc);                                          // fallback outside the limits
  pc = small_pc(5, 4, QpAlgorithm::kBleic, 1);
  pc.F = MatrixXd::Zero(1, 2);
  pc.f_max = VectorXd::Zero(1);
  pc.slack_weight = 1;
  rejected(pc);                                          // F is not q x r
  pc.F = MatrixXd::Zero(1, 3);
  pc.slack_weight = -1;
  rejected(pc);                                          // negative slack weight
  pc.slack_weight = 1;
  pc.algorithm = QpAlgorithm::kQuickQp;
  rejected(pc);                                          // QuickQP takes no linear constraints
  // Non-finite weights: the solve fails, the fallback input is applied and the status says why.
  controllers::PredictiveController ctrl(kThreeTank, small_pc(5, 4, QpAlgorithm::kDenseIpm, 1));
  plants::NarxRegressor h(kThreeTank);
  h.reset(VectorXd::Zero(3), VectorXd::Zero(2));
  MatrixXd Z = MatrixXd::Zero(3, kThreeTank.n());
  Z(0, 0) = std::nan("");
  const VectorXd u = ctrl.step(Z, h, VectorXd::Ones(2));
  EXPECT_FALSE(ctrl.status().ok);
  EXPECT_FALSE(ctrl.status().what.empty());
  EXPECT_EQ(u, VectorXd::Zero(2));
}

// The loop's QP solver against Ipopt on randomized problems of the three-tank shape (np = 20,
// nc = 19, the limits (4.50) scaled so that some bind): objectives agree to 1e-7 relative, solutions
// to 1e-4 of the box width, and both meet the KKT conditions (largest projected-gradient residual
// printed).
TEST(Predictive, AlglibAgreesWithIpoptOnRandomizedQps) {
  core::Rng rng = core::make_rng(kSeed, 9);
  double worst_objective = 0, worst_x = 0, worst_kkt_alglib = 0, worst_kkt_ipopt = 0;
  const int trials = smcv_test::sample(20);
  for (int trial = 0; trial < trials; ++trial) {
    const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.3);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    const double limit = core::uniform(rng, 0.05, 2);
    controllers::PredictiveController ctrl(kThreeTank, small_pc(20, 19, controllers::QpAlgorithm::kBleic, limit));
    ctrl.step(Z, h, random_vector(rng, 2, 2));
    ASSERT_TRUE(ctrl.status().ok) << ctrl.status().what;
    const MatrixXd& G = ctrl.G();
    const VectorXd& d = ctrl.d();
    const int n = static_cast<int>(d.size());
    numerics::DenseNlp nlp;
    nlp.x_lower.assign(n, -limit);
    nlp.x_upper.assign(n, limit);
    nlp.x_start.assign(n, 0.0);
    nlp.objective = [&](const double* x) {
      const Eigen::Map<const VectorXd> u(x, n);
      return 0.5 * u.dot(G * u) + d.dot(u);
    };
    nlp.gradient = [&](const double* x, double* g) {
      Eigen::Map<VectorXd>(g, n) = G * Eigen::Map<const VectorXd>(x, n) + d;
    };
    const auto ip = numerics::solve_with_ipopt(nlp, 1e-12);
    ASSERT_TRUE(ip.converged) << ip.message;
    const VectorXd u_ip = Eigen::Map<const VectorXd>(ip.x.data(), n);
    const VectorXd& u_al = ctrl.solution();
    auto objective = [&](const VectorXd& u) { return 0.5 * u.dot(G * u) + d.dot(u); };
    auto kkt = [&](const VectorXd& u) {   // projected gradient: 0 at a box-QP optimum
      const VectorXd g = G * u + d;
      const VectorXd moved = (u - g).cwiseMax(-limit).cwiseMin(limit);
      return (u - moved).cwiseAbs().maxCoeff();
    };
    const double scale = std::max(1.0, std::abs(objective(u_ip)));
    worst_objective = std::max(worst_objective, std::abs(objective(u_al) - objective(u_ip)) / scale);
    worst_x = std::max(worst_x, (u_al - u_ip).cwiseAbs().maxCoeff() / (2 * limit));
    worst_kkt_alglib = std::max(worst_kkt_alglib, kkt(u_al));
    worst_kkt_ipopt = std::max(worst_kkt_ipopt, kkt(u_ip));
  }
  std::printf("seed %llu, %d QPs (38 variables): |f_alglib - f_ipopt| / |f| <= %.3g, |x_alglib - x_ipopt| / width <= %.3g, "
              "KKT residual alglib %.3g, ipopt %.3g\n",
              kSeed, trials, worst_objective, worst_x, worst_kkt_alglib, worst_kkt_ipopt);
  EXPECT_LT(worst_objective, 1e-7);
  EXPECT_LT(worst_x, 1e-4);
  EXPECT_LT(worst_kkt_alglib, 1e-6);
  EXPECT_LT(worst_kkt_ipopt, 1e-6);
}

// Checks G of (4.40), built from the block-Toeplitz structure of T M, against the direct product
// M^T T^T Q~ T M + R~ of the controller's own T M (a second formulation), for horizons with nc = np - 1, nc < np - 1
// and nc = 1, and a Q that is not diagonal: equal to 1e-13 relative; d against M^T T^T Q~ Q x~ likewise.
TEST(Predictive, HessianFromTheToeplitzStructureEqualsTheDirectProduct) {
  core::Rng rng = core::make_rng(kSeed, 13);
  double worst = 0;
  for (const auto& [np, nc] : std::vector<std::pair<int, int>>{{20, 19}, {12, 5}, {6, 1}, {30, 2}}) {
    auto pc = small_pc(np, nc, controllers::QpAlgorithm::kActiveSet, 1);
    pc.Q_cont = (MatrixXd(2, 2) << 2, 0.5, 0.5, 1).finished();
    pc.R_cont = (MatrixXd(2, 2) << 0.3, 0.1, 0.1, 0.2).finished();
    controllers::PredictiveController ctrl(kThreeTank, pc);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    ctrl.step(random_matrix(rng, 3, kThreeTank.n(), 0.3), h, random_vector(rng, 2, 1));
    const MatrixXd& TM = ctrl.prediction_forced();
    MatrixXd Qb = MatrixXd::Zero(TM.rows(), TM.rows()), Rb = MatrixXd::Zero(TM.cols(), TM.cols());
    for (int i = 0; i < np; ++i) Qb.block(2 * i, 2 * i, 2, 2) = pc.Q_cont;
    for (int c = 0; c < nc; ++c) Rb.block(2 * c, 2 * c, 2, 2) = pc.R_cont;
    const MatrixXd G = TM.transpose() * Qb * TM + Rb;
    const VectorXd d = TM.transpose() * Qb * (ctrl.prediction_free() * ctrl.augmented_state());
    worst = std::max(worst, (ctrl.G() - G).cwiseAbs().maxCoeff() / G.cwiseAbs().maxCoeff());
    worst = std::max(worst, (ctrl.d() - d).cwiseAbs().maxCoeff() / std::max(1e-300, d.cwiseAbs().maxCoeff()));
    EXPECT_EQ(ctrl.G(), ctrl.G().transpose());
  }
  std::printf("seed %llu: G and d against the direct products, worst relative %.3g\n", kSeed, worst);
  EXPECT_LT(worst, 1e-13);
}

// Checks that the predictive step with the active set allocates nothing: box constraints only, and with soft rows
// (B.4)-(B.7) whose slacks are eliminated (np = 20, nc = 19, 10 steps on changing weights).
TEST(Predictive, ActiveSetStepDoesNotAllocate) {
  core::Rng rng = core::make_rng(kSeed, 15);
  for (int soft = 0; soft < 2; ++soft) {
    auto pc = small_pc(20, 19, controllers::QpAlgorithm::kActiveSet, 0.5);
    if (soft) {
      pc.F = (MatrixXd(1, 3) << 0, 0, 1).finished();
      pc.f_max = VectorXd::Constant(1, 0.0);
      pc.slack_weight = 10;
    }
    controllers::PredictiveController ctrl(kThreeTank, pc);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    std::vector<MatrixXd> Zs;
    for (int k = 0; k < 10; ++k) Zs.push_back(random_matrix(rng, 3, kThreeTank.n(), 0.3));
    const VectorXd z_ref = random_vector(rng, 2, 1);
    ctrl.step(Zs[0], h, z_ref);
    const smcv_test::AllocationCounter news;
    int violated = 0;
    for (int k = 0; k < 10; ++k) {
      ctrl.step(Zs[static_cast<std::size_t>(k)], h, z_ref);
      EXPECT_TRUE(ctrl.status().ok) << ctrl.status().what;
      for (int i = 0; i < ctrl.slacks().size(); ++i) violated += ctrl.slacks()(i) > 0;
    }
    EXPECT_EQ(news.count(), 0) << (soft ? "with soft rows" : "box only");
    if (soft) {
      EXPECT_GT(violated, 0);   // the rows bind: the soft-row path ran
    }
  }
}

// Checks the suite's active-set solver (numerics/box_qp.hpp) as the predictive controller's: on 20 randomized
// three-tank problems (np = 20, nc = 19) its solution has a KKT residual below 1e-12, an objective no higher than
// ALGLIB BLEIC's (to 1e-12 relative) and the same bound set as BLEIC's where BLEIC is 1e-9 of the width from a bound.
TEST(Predictive, ActiveSetAgreesWithAlglib) {
  core::Rng rng = core::make_rng(kSeed, 14);
  double worst_kkt = 0, worst_gap = 0;
  int bound = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.3);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    const VectorXd z_ref = random_vector(rng, 2, 2);
    const double limit = core::uniform(rng, 0.05, 2);
    controllers::PredictiveController mine(kThreeTank, small_pc(20, 19, controllers::QpAlgorithm::kActiveSet, limit));
    controllers::PredictiveController bleic(kThreeTank, small_pc(20, 19, controllers::QpAlgorithm::kBleic, limit));
    mine.step(Z, h, z_ref);
    bleic.step(Z, h, z_ref);
    ASSERT_TRUE(mine.status().ok) << mine.status().what;
    ASSERT_TRUE(bleic.status().ok) << bleic.status().what;
    const MatrixXd& G = mine.G();
    const VectorXd& d = mine.d();
    auto f = [&](const VectorXd& u) { return 0.5 * u.dot(G * u) + d.dot(u); };
    const VectorXd& u = mine.solution();
    const VectorXd g = G * u + d;
    worst_kkt = std::max(worst_kkt, (u - (u - g).cwiseMax(-limit).cwiseMin(limit)).cwiseAbs().maxCoeff());
    const double scale = std::max(1.0, std::abs(f(bleic.solution())));
    worst_gap = std::max(worst_gap, (f(u) - f(bleic.solution())) / scale);
    for (int i = 0; i < u.size(); ++i) {
      const double b = bleic.solution()(i);
      const bool bleic_at = std::min(b + limit, limit - b) <= 1e-9 * 2 * limit;
      const bool mine_at = std::abs(u(i)) == limit;
      bound += mine_at;
      EXPECT_EQ(mine_at, bleic_at) << "trial " << trial << ", variable " << i;
    }
  }
  std::printf("seed %llu, 20 QPs: KKT residual %.3g, f - f_bleic <= %.3g relative, %d variables at a bound\n", kSeed,
              worst_kkt, worst_gap, bound);
  EXPECT_LT(worst_kkt, 1e-12);
  EXPECT_LT(worst_gap, 1e-12);
  EXPECT_GT(bound, 20);
}

// The soft-constrained QP (B.5)-(B.7) against Ipopt on the same problem: variables [u; nu], the input
// box, nu >= 0 and the rows TMf u - nu <= f_max - Qf x~ (10 randomized problems, np = 10, nc = 9,
// h3 bounded 0.05 below its unconstrained prediction): objectives agree to 1e-6 relative (BLEIC ends up
// to 1.4e-7 above Ipopt's optimum on these problems, whatever its tolerance below 1e-10; below it by at most
// Ipopt's own accuracy, 1e-7 relative: 2.7e-8 on one of them). Ipopt's lower f is its rows' violation: with its
// slacks made feasible its point is no better than the active set's (numerics/soft_row_qp.hpp), which is never
// above BLEIC's or that point's and agrees with BLEIC to 1e-6.
TEST(Predictive, SoftConstrainedQpAgreesWithIpopt) {
  core::Rng rng = core::make_rng(kSeed, 11);
  double worst = 0, worst_active = 0;
  const int trials = smcv_test::sample(10);
  for (int trial = 0; trial < trials; ++trial) {
    const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    const VectorXd z_ref = random_vector(rng, 2, 2);
    auto pc = small_pc(10, 9, controllers::QpAlgorithm::kBleic, 3);
    pc.F = (MatrixXd(1, 3) << 0, 0, 1).finished();
    pc.f_max = VectorXd::Constant(1, 1e6);
    pc.slack_weight = core::uniform(rng, 0.5, 50);
    controllers::PredictiveController probe(kThreeTank, pc);
    probe.step(Z, h, z_ref);
    const VectorXd f = probe.constraint_free() * probe.augmented_state() + probe.constraint_forced() * probe.solution();
    pc.f_max(0) = f.tail(9).maxCoeff() - 0.05;
    controllers::PredictiveController ctrl(kThreeTank, pc);
    ctrl.step(Z, h, z_ref);
    ASSERT_TRUE(ctrl.status().ok) << ctrl.status().what;
    const MatrixXd& G = ctrl.G();
    const VectorXd& d = ctrl.d();
    const MatrixXd& A = ctrl.constraint_forced();
    const VectorXd b = VectorXd::Constant(A.rows(), pc.f_max(0)) - ctrl.constraint_free() * ctrl.augmented_state();
    const int nu = static_cast<int>(d.size()), ns = static_cast<int>(A.rows()), n = nu + ns;
    const double w = pc.slack_weight;
    auto objective = [&](const VectorXd& x) {
      return 0.5 * x.head(nu).dot(G * x.head(nu)) + d.dot(x.head(nu)) + 0.5 * w * x.tail(ns).squaredNorm();
    };
    numerics::DenseNlp nlp;
    nlp.x_lower.assign(n, 0.0);
    nlp.x_upper.assign(n, 1e20);
    for (int i = 0; i < nu; ++i) nlp.x_lower[i] = -3, nlp.x_upper[i] = 3;
    nlp.x_start.assign(n, 0.0);
    for (int i = nu; i < n; ++i) nlp.x_start[i] = 10;   // feasible: the slacks cover every row
    nlp.g_lower.assign(ns, -1e20);
    nlp.g_upper.assign(b.data(), b.data() + ns);
    nlp.objective = [&](const double* x) { return objective(Eigen::Map<const VectorXd>(x, n)); };
    nlp.gradient = [&](const double* x, double* g) {
      const Eigen::Map<const VectorXd> v(x, n);
      Eigen::Map<VectorXd> out(g, n);
      out.head(nu) = G * v.head(nu) + d;
      out.tail(ns) = w * v.tail(ns);
    };
    nlp.constraints = [&](const double* x, double* g) {
      const Eigen::Map<const VectorXd> v(x, n);
      Eigen::Map<VectorXd>(g, ns) = A * v.head(nu) - v.tail(ns);
    };
    nlp.jacobian = [&](const double*, double* jac) {
      for (int r = 0; r < ns; ++r)
        for (int c = 0; c < n; ++c) jac[r * n + c] = c < nu ? A(r, c) : (c - nu == r ? -1.0 : 0.0);
    };
    const auto ip = numerics::solve_with_ipopt(nlp, 1e-12);
    ASSERT_TRUE(ip.converged) << ip.message;
    VectorXd x_al(n);
    x_al << ctrl.solution(), ctrl.slacks();
    const double f_ip = objective(Eigen::Map<const VectorXd>(ip.x.data(), n)), f_al = objective(x_al);
    worst = std::max(worst, std::abs(f_al - f_ip) / std::max(1.0, std::abs(f_ip)));
    EXPECT_GE(f_al, f_ip - 1e-7 * std::max(1.0, std::abs(f_ip))) << "Ipopt's optimum is not below ALGLIB's: " << (f_al - f_ip);
    // The active set with the slacks eliminated (numerics/soft_row_qp.hpp): the exact optimum, never above either.
    auto pa = pc;
    pa.algorithm = controllers::QpAlgorithm::kActiveSet;
    controllers::PredictiveController act(kThreeTank, pa);
    act.step(Z, h, z_ref);
    ASSERT_TRUE(act.status().ok) << act.status().what;
    VectorXd x_act(n);
    x_act << act.solution(), act.slacks();
    const double f_act = objective(x_act);
    // Ipopt's point with its slacks made feasible, nu = max(0, A u - b): its objective is then no optimum's lower
    // bound by the rows' violation tolerance (Ipopt's own f is up to 1.4e-7 lower by violating the rows that much).
    VectorXd x_ip_feasible = Eigen::Map<const VectorXd>(ip.x.data(), n);
    x_ip_feasible.tail(ns) = (A * x_ip_feasible.head(nu) - b).cwiseMax(0.0);
    const double f_ip_feasible = objective(x_ip_feasible);
    EXPECT_LE(f_act, std::min(f_ip_feasible, f_al) + 1e-12 * std::max(1.0, std::abs(f_ip)))
        << (f_act - f_ip_feasible) << ", " << (f_act - f_al);
    worst_active = std::max(worst_active, std::abs(f_act - f_al) / std::max(1.0, std::abs(f_al)));
  }
  std::printf("seed %llu, %d soft-constrained QPs (28 variables, 10 rows): |f_alglib - f_ipopt| / |f| <= %.3g, "
              "|f_active_set - f_alglib| / |f| <= %.3g\n",
              kSeed, trials, worst, worst_active);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_active, 1e-6);
}

// Checks the polytope constraint A_c u_vec <= b_c (4.35) against Ipopt on the same problem: one row per control
// step, u1 + u2 <= c with c 0.8 of the unconstrained optimum's largest u1 + u2 (so that it binds), 10
// randomized problems (np = 10, nc = 9, BLEIC and DENSE-IPM): the solution feasible to 1e-9, every row's
// activity matched, and the objective within 1e-6 relative of Ipopt's (never below it).
TEST(Predictive, PolytopeConstrainedQpAgreesWithIpopt) {
  core::Rng rng = core::make_rng(kSeed, 13);
  double worst = 0;
  int binding = 0;
  const int trials = smcv_test::sample(10);
  for (int trial = 0; trial < trials; ++trial) {
    const MatrixXd Z = random_matrix(rng, 3, kThreeTank.n(), 0.25);
    plants::NarxRegressor h(kThreeTank);
    h.reset(random_vector(rng, 3, 1), random_vector(rng, 2, 1));
    const VectorXd z_ref = random_vector(rng, 2, 2);
    const auto algorithm = trial % 2 ? controllers::QpAlgorithm::kDenseIpm : controllers::QpAlgorithm::kBleic;
    auto pc = small_pc(10, 9, algorithm, 3);
    controllers::PredictiveController probe(kThreeTank, pc);
    probe.step(Z, h, z_ref);
    const int nv = static_cast<int>(probe.solution().size()), nc = pc.nc;
    double most = -HUGE_VAL;
    for (int c = 0; c < nc; ++c) most = std::max(most, probe.solution()(2 * c) + probe.solution()(2 * c + 1));
    const double limit = most > 0 ? 0.8 * most : 1.25 * most;
    pc.A_c = MatrixXd::Zero(nc, nv);
    for (int c = 0; c < nc; ++c) pc.A_c(c, 2 * c) = pc.A_c(c, 2 * c + 1) = 1;
    pc.b_c = VectorXd::Constant(nc, limit);
    controllers::PredictiveController ctrl(kThreeTank, pc);
    ctrl.step(Z, h, z_ref);
    ASSERT_TRUE(ctrl.status().ok) << ctrl.status().what;
    const VectorXd& x = ctrl.solution();
    EXPECT_LE((pc.A_c * x - pc.b_c).maxCoeff(), 1e-9) << "trial " << trial;
    const MatrixXd& G = ctrl.G();
    const VectorXd& d = ctrl.d();
    auto objective = [&](const VectorXd& v) { return 0.5 * v.dot(G * v) + d.dot(v); };
    numerics::DenseNlp nlp;
    nlp.x_lower.assign(nv, -3.0);
    nlp.x_upper.assign(nv, 3.0);
    nlp.x_start.assign(nv, std::min(0.0, limit / 2));
    nlp.g_lower.assign(nc, -1e20);
    nlp.g_upper.assign(pc.b_c.data(), pc.b_c.data() + nc);
    nlp.objective = [&](const double* v) { return objective(Eigen::Map<const VectorXd>(v, nv)); };
    nlp.gradient = [&](const double* v, double* g) { Eigen::Map<VectorXd>(g, nv) = G * Eigen::Map<const VectorXd>(v, nv) + d; };
    nlp.constraints = [&](const double* v, double* g) { Eigen::Map<VectorXd>(g, nc) = pc.A_c * Eigen::Map<const VectorXd>(v, nv); };
    nlp.jacobian = [&](const double*, double* jac) {
      for (int r = 0; r < nc; ++r)
        for (int c = 0; c < nv; ++c) jac[r * nv + c] = pc.A_c(r, c);
    };
    const auto ip = numerics::solve_with_ipopt(nlp, 1e-12);
    ASSERT_TRUE(ip.converged) << ip.message;
    const Eigen::Map<const VectorXd> xi(ip.x.data(), nv);
    const double f_ip = objective(xi), f_al = objective(x);
    worst = std::max(worst, std::abs(f_al - f_ip) / std::max(1.0, std::abs(f_ip)));
    EXPECT_GE(f_al, f_ip - 1e-9 * std::max(1.0, std::abs(f_ip)));
    for (int r = 0; r < nc; ++r) {   // the same rows active in both (slack below 1e-6 of the bound's scale)
      const bool al_active = pc.b_c(r) - pc.A_c.row(r).dot(x) < 1e-6, ip_active = pc.b_c(r) - pc.A_c.row(r).dot(xi) < 1e-6;
      EXPECT_EQ(al_active, ip_active) << "trial " << trial << ", row " << r;
      binding += al_active;
    }
  }
  std::printf("seed %llu, %d polytope QPs (18 variables, 9 rows): |f_alglib - f_ipopt| / |f| <= %.3g, %d rows binding\n", kSeed, trials,
              worst, binding);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(binding, trials) << "the polytope must bind for the comparison to mean something";
  auto bad = small_pc(10, 9, controllers::QpAlgorithm::kQuickQp, 3);
  bad.A_c = MatrixXd::Ones(1, 18);
  bad.b_c = VectorXd::Ones(1);
  EXPECT_THROW(controllers::PredictiveController(kThreeTank, bad), core::InvalidParameter);   // QuickQP: boxes only
  bad.algorithm = controllers::QpAlgorithm::kBleic;
  bad.A_c = MatrixXd::Ones(1, 17);
  EXPECT_THROW(controllers::PredictiveController(kThreeTank, bad), core::InvalidParameter);   // not nc m columns
}
