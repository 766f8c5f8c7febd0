// Section 4.1.3 end to end: training with (4.51), then min-LS and the predictive controller tracking
// (4.52)-(4.53), against Table 4.2 under the printed readings (the means over t = 0 ... 1500, z_ref,k in
// (4.36), the rank of (4.26) to machine precision) and, pinned, under the other ones. Both readings of
// (4.51) are run; the thesis values live here, not in the library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/studies/model_free/three_tank_experiment.hpp"

using namespace smcv;

namespace {

// As printed: N = 1501 samples, z_ref,k, the rank to machine precision (2 eps for the 2 x 2 L N_k).
analysis::ThreeTankExperiment section413(analysis::TrainingReading reading, bool printed = true) {
  analysis::ThreeTankExperiment x;
  x.plant = {0.0154, 5e-5, 0.6, 1e-4, 0.22, 0.28, 0.27};   // Table 4.1
  x.shape = {3, 2, 2, 2};                                   // all levels, two pumps, ny = nu = 2
  x.kalman = {0.001, 0.01, 1e10, 1.0};                      // alpha, beta, P_0 = 1e10 I, zeta_0 = 1
  x.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  x.rank_tolerance = printed ? 4.4e-16 : 1e-10;
  x.Ts = 1;
  x.training_s = 5000;
  x.run_s = 1500;
  x.reading = reading;
  x.samples = printed ? analysis::RunSamples::kZeroToEnd : analysis::RunSamples::kAfterEachStep;
  x.pc_reference = printed ? analysis::PredictiveReference::kCurrent : analysis::PredictiveReference::kNext;
  return x;
}

// Table 4.2, min-LS: mean u^2 = 2.7332569e-9, mean e^2 = 0.0032333.
constexpr double kThesisU2 = 2.7332569e-9, kThesisE2 = 0.0032333;
// This suite's min-LS under the printed readings (every_second).
constexpr double kPrintedU2 = 2.7421575e-9, kPrintedE2 = 0.0031380518;

}  // namespace

TEST(ThreeTankExperiment, MinLsAgainstTable42) {
  for (auto reading : {analysis::TrainingReading::kEverySecond, analysis::TrainingReading::kBlocksOf333s}) {
    const auto r = analysis::run_min_ls(section413(reading));
    std::printf("reading %s: mean u^2 %.8g (thesis %.8g), mean e^2 %.8g (thesis %.8g), final ||dZ|| %.3g, healthy %d\n",
                reading == analysis::TrainingReading::kEverySecond ? "every second" : "333 s blocks", r.mean_u2,
                kThesisU2, r.mean_e2, kThesisE2, r.final_weight_change, r.identifier_healthy);
    EXPECT_TRUE(r.identifier_healthy);
    // Within 2 % (u^2) and 6 % (e^2) of the thesis: the text does not say how the min-LS input meets
    // (4.50) (here: clamped), nor which reading of (4.51) it ran; e^2 stays about 3 % below (unexplained).
    EXPECT_NEAR(r.mean_u2, kThesisU2, 0.02 * kThesisU2);
    EXPECT_NEAR(r.mean_e2, kThesisE2, 0.06 * kThesisE2);
  }
  // This suite's own values, pinned (seedless: the experiment is deterministic), under the printed
  // readings and under the other ones (the 1500 samples after each step, the rank cut at 1e-10).
  const auto r = analysis::run_min_ls(section413(analysis::TrainingReading::kEverySecond));
  EXPECT_NEAR(r.mean_u2, kPrintedU2, 1e-6 * kPrintedU2);
  EXPECT_NEAR(r.mean_e2, kPrintedE2, 1e-6 * kPrintedE2);
  const auto other = analysis::run_min_ls(section413(analysis::TrainingReading::kEverySecond, false));
  EXPECT_NEAR(other.mean_u2, 2.7724807e-9, 1e-6 * 2.7724807e-9);
  EXPECT_NEAR(other.mean_e2, 0.0030840255, 1e-6 * 0.0030840255);
}

namespace {

// Table 4.2, PC np = 10 ... 90 (rows 0 ... 8), nc = np - 1. Q_cont = R_cont = I, the limits (4.50) as hard input
// constraints, the box QP solved exactly by the active set (the shipped scenario's solver).
controllers::PredictiveParams table42_pc(int row) {
  controllers::PredictiveParams pc;
  pc.np = 10 * (row + 1);
  pc.nc = pc.np - 1;
  pc.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  pc.Q_cont = Eigen::MatrixXd::Identity(2, 2);
  pc.R_cont = Eigen::MatrixXd::Identity(2, 2);
  pc.u_min = Eigen::VectorXd::Zero(2);
  pc.u_max = Eigen::VectorXd::Constant(2, 1e-4);
  pc.fallback_u = Eigen::VectorXd::Zero(2);
  pc.algorithm = controllers::QpAlgorithm::kActiveSet;
  pc.tolerance = 1e-12;
  return pc;
}
constexpr double kThesisPcU2[] = {2.7643026e-9, 2.7650868e-9, 2.7655725e-9, 2.7665269e-9, 2.7666369e-9,
                                  2.7669043e-9, 2.7672953e-9, 2.7743995e-9, 2.7746371e-9};
constexpr double kThesisPcE2[] = {0.0032186, 0.0032099, 0.0032064, 0.0032047, 0.0032041,
                                  0.0032039, 0.0032039, 0.0032062, 0.0032063};

// The largest relative move of a Table 4.2 PC figure under a 1e-12 relative change of P_0 (np = 50's
// e^2: 0.077 %), rounded up.
constexpr double kTable42RoundingSensitivity = 1e-3;

}  // namespace

// Every PC row of Table 4.2 within 0.5 % (u^2 and e^2) under the printed readings (measured: e^2 within
// 0.07 %, u^2 within 0.13 %, the largest at np = 80-90, where the thesis's e^2 rises and these do not),
// and e^2 non-increasing in np up to 70 as in the table, within the rows' rounding sensitivity: a change
// of P_0 by 1e-12 relative moves np = 50 by 0.08 % (e^2) and 0.2 % (u^2), the other rows by at most
// 0.004 % and 0.03 % (docs/thesis-values.md), and the thesis's step from np = 40 to 50 is 0.019 %. The
// other readings (z_ref,k+1, the 1500 samples after each step) miss np = 10 by more than 2 %: the
// tolerance tells the readings apart. 30 s.
TEST(ThreeTankExperiment, PredictiveAgainstTable42) {
  double previous = HUGE_VAL;
  for (int row = 0; row < 9; ++row) {
    const auto r = analysis::run_predictive(section413(analysis::TrainingReading::kEverySecond), table42_pc(row));
    std::printf("PC np=%d: mean u^2 %.8g (thesis %.8g, %+.2f %%), mean e^2 %.8g (thesis %.8g, %+.2f %%), failed solves %d\n",
                10 * (row + 1), r.mean_u2, kThesisPcU2[row], 100 * (r.mean_u2 / kThesisPcU2[row] - 1), r.mean_e2,
                kThesisPcE2[row], 100 * (r.mean_e2 / kThesisPcE2[row] - 1), r.failed_solves);
    EXPECT_EQ(r.failed_solves, 0);
    EXPECT_NEAR(r.mean_u2, kThesisPcU2[row], 0.005 * kThesisPcU2[row]);
    EXPECT_NEAR(r.mean_e2, kThesisPcE2[row], 0.005 * kThesisPcE2[row]);
    if (row <= 6) {
      EXPECT_LE(r.mean_e2, previous * (1 + kTable42RoundingSensitivity));
    }
    previous = r.mean_e2;
  }
  const auto other = analysis::run_predictive(section413(analysis::TrainingReading::kEverySecond, false), table42_pc(0));
  EXPECT_GT(std::abs(other.mean_e2 / kThesisPcE2[0] - 1), 0.02);
}

// Fig. 4.5: np = 60, nc = 59, h3 <= 0.3 m (4.55) as a soft constraint with W = w I (B.4). The thesis
// shows the levels only as figures: without the slack term (w = 0) h3 overshoots the bound, with w = 100
// it is "almost satisfied". w = 5 (between the two) is in the report; here 0 and 100 (22 s).
TEST(ThreeTankExperiment, SoftConstraintOnH3Fig45) {
  double max_h3[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    controllers::PredictiveParams pc = table42_pc(5);   // np = 60, nc = 59, the soft rows' slacks eliminated
    pc.F = (Eigen::MatrixXd(1, 3) << 0, 0, 1).finished();
    pc.f_max = Eigen::VectorXd::Constant(1, 0.3);
    pc.slack_weight = i == 0 ? 0.0 : 100.0;
    const auto r = analysis::run_predictive(section413(analysis::TrainingReading::kEverySecond), pc);
    std::printf("w = %g: max h3 %.5f m, mean e^2 %.6g, mean u^2 %.6g, failed solves %d\n", pc.slack_weight, r.max_h3,
                r.mean_e2, r.mean_u2, r.failed_solves);
    EXPECT_EQ(r.failed_solves, 0);
    max_h3[i] = r.max_h3;
  }
  EXPECT_GT(max_h3[0], 0.33);           // the constraint matters: unconstrained, h3 reaches 0.359 m
  EXPECT_LT(max_h3[1], 0.3 + 0.005);    // enforced: 0.3012 m
}

// Checks the hard input polytope (4.35), q1 + q2 <= 1.5e-4 m^3/s at every step of the control horizon (each pump
// alone reaches 1e-4): every applied inflow pair of the closed loop keeps it (to 1e-12 of the bound, the QP's
// tolerance), and the same controller without it exceeds it while the tanks fill.
TEST(ThreeTankExperiment, InputPolytopeIsKeptAndWithoutItExceeded) {
  auto x = section413(analysis::TrainingReading::kEverySecond);
  double worst[2] = {-HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < 2; ++i) {
    controllers::PredictiveParams pc = table42_pc(1);   // np = 20, nc = 19
    if (i == 1) {
      pc.algorithm = controllers::QpAlgorithm::kBleic;   // the polytope's rows need general linear constraints
      pc.A_c = Eigen::MatrixXd::Zero(pc.nc, 2 * pc.nc);
      for (int c = 0; c < pc.nc; ++c) pc.A_c(c, 2 * c) = pc.A_c(c, 2 * c + 1) = 1;
      pc.b_c = Eigen::VectorXd::Constant(pc.nc, 1.5e-4);
    }
    const auto r = analysis::run_predictive(x, pc);
    EXPECT_EQ(r.failed_solves, 0);
    for (std::size_t k = 0; k < r.q1.size(); ++k) worst[i] = std::max(worst[i], r.q1[k] + r.q2[k] - 1.5e-4);
    std::printf("%s: max q1 + q2 - 1.5e-4 = %.3g m^3/s, mean e^2 %.6g\n", i ? "with (4.35)" : "without", worst[i], r.mean_e2);
  }
  EXPECT_GT(worst[0], 1e-5);            // without it the pumps run together above the bound
  EXPECT_LE(worst[1], 1e-12 * 1.5e-4);  // with it, never above
}
