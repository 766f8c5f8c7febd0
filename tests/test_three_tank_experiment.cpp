// Section 4.1.3 end to end: training with (4.51), then min-LS tracking of (4.52)-(4.53), against the
// first row of Table 4.2. Both readings of (4.51) are run; the thesis values live here, not in the library.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "analysis/studies/model_free/three_tank_experiment.hpp"

using namespace smcv;

namespace {

analysis::ThreeTankExperiment section413(analysis::TrainingReading reading) {
  analysis::ThreeTankExperiment x;
  x.plant = {0.0154, 5e-5, 0.6, 1e-4, 0.22, 0.28, 0.27};   // Table 4.1
  x.shape = {3, 2, 2, 2};                                   // all levels, two pumps, ny = nu = 2
  x.kalman = {0.001, 0.01, 1e10, 1.0};                      // alpha, beta, P_0 = 1e10 I, zeta_0 = 1
  x.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  x.rank_tolerance = 1e-10;
  x.Ts = 1;
  x.training_s = 5000;
  x.run_s = 1500;
  x.reading = reading;
  return x;
}

// Table 4.2, min-LS: mean u^2 = 2.7332569e-9, mean e^2 = 0.0032333.
constexpr double kThesisU2 = 2.7332569e-9, kThesisE2 = 0.0032333;

}  // namespace

TEST(ThreeTankExperiment, MinLsAgainstTable42) {
  for (auto reading : {analysis::TrainingReading::kEverySecond, analysis::TrainingReading::kBlocksOf333s}) {
    const auto r = analysis::run_min_ls(section413(reading));
    std::printf("reading %s: mean u^2 %.8g (thesis %.8g), mean e^2 %.8g (thesis %.8g), final ||dZ|| %.3g, healthy %d\n",
                reading == analysis::TrainingReading::kEverySecond ? "every second" : "333 s blocks", r.mean_u2,
                kThesisU2, r.mean_e2, kThesisE2, r.final_weight_change, r.identifier_healthy);
    EXPECT_TRUE(r.identifier_healthy);
    double pre = 0;   // the error taken before each step, e_k = z_ref(t_k) - L y_k, k = 0 .. N - 1, y_0 = 0
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      const Eigen::Vector2d z = k == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(r.h1[k - 1], r.h2[k - 1]);
      pre += (analysis::three_tank_reference(k * 1.0) - z).squaredNorm();
    }
    std::printf("  error before each step: mean e^2 %.8g\n", pre / r.t.size());
    // Within 2 % (u^2) and 6 % (e^2) of the thesis: the text does not say whether e is taken before or
    // after the step, nor how the min-LS input meets (4.50) (here: clamped), nor the reading of (4.51).
    EXPECT_NEAR(r.mean_u2, kThesisU2, 0.02 * kThesisU2);
    EXPECT_NEAR(r.mean_e2, kThesisE2, 0.06 * kThesisE2);
  }
  // This suite's own values, pinned (seedless: the experiment is deterministic).
  const auto r = analysis::run_min_ls(section413(analysis::TrainingReading::kEverySecond));
  EXPECT_NEAR(r.mean_u2, 2.7661375e-9, 1e-6 * 2.7661375e-9);
  EXPECT_NEAR(r.mean_e2, 0.0030821747, 1e-6 * 0.0030821747);
}

namespace {

// Table 4.2, PC np = 10 ... 90 (rows 0 ... 8), nc = np - 1. Q_cont = R_cont = I, the limits (4.50) as hard input
// constraints, ALGLIB BLEIC (bench/: the fastest of minqp's algorithms on these box QPs).
void predictive_rows(const std::vector<int>& rows) {
  const double thesis_u2[] = {2.7643026e-9, 2.7650868e-9, 2.7655725e-9, 2.7665269e-9, 2.7666369e-9,
                              2.7669043e-9, 2.7672953e-9, 2.7743995e-9, 2.7746371e-9};
  const double thesis_e2[] = {0.0032186, 0.0032099, 0.0032064, 0.0032047, 0.0032041,
                              0.0032039, 0.0032039, 0.0032062, 0.0032063};
  double min_ls_e2 = analysis::run_min_ls(section413(analysis::TrainingReading::kEverySecond)).mean_e2;
  for (int row : rows) {
    controllers::PredictiveParams pc;
    pc.np = 10 * (row + 1);
    pc.nc = pc.np - 1;
    pc.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
    pc.Q_cont = Eigen::MatrixXd::Identity(2, 2);
    pc.R_cont = Eigen::MatrixXd::Identity(2, 2);
    pc.u_min = Eigen::VectorXd::Zero(2);
    pc.u_max = Eigen::VectorXd::Constant(2, 1e-4);
    pc.fallback_u = Eigen::VectorXd::Zero(2);
    pc.algorithm = controllers::QpAlgorithm::kBleic;
    pc.tolerance = 1e-12;
    const auto r = analysis::run_predictive(section413(analysis::TrainingReading::kEverySecond), pc);
    std::printf("PC np=%d: mean u^2 %.8g (thesis %.8g, %+.2f %%), mean e^2 %.8g (thesis %.8g, %+.2f %%), failed solves %d\n",
                pc.np, r.mean_u2, thesis_u2[row], 100 * (r.mean_u2 / thesis_u2[row] - 1), r.mean_e2, thesis_e2[row],
                100 * (r.mean_e2 / thesis_e2[row] - 1), r.failed_solves);
    EXPECT_EQ(r.failed_solves, 0);
    EXPECT_NEAR(r.mean_u2, thesis_u2[row], 0.02 * thesis_u2[row]);
    EXPECT_NEAR(r.mean_e2, thesis_e2[row], 0.06 * thesis_e2[row]);
    if (row == 0) {
      EXPECT_LT(r.mean_e2, min_ls_e2);   // as in Table 4.2: the horizon helps
    }
  }
}

}  // namespace

// np = 10 and 60 here (6 s); all nine rows take 28 s and belong to the experiment's report section.
TEST(ThreeTankExperiment, PredictiveAgainstTable42) { predictive_rows({0, 5}); }

// Fig. 4.5: np = 60, nc = 59, h3 <= 0.3 m (4.55) as a soft constraint with W = w I (B.4). The thesis
// shows the levels only as figures: without the slack term (w = 0) h3 overshoots the bound, with w = 100
// it is "almost satisfied". w = 5 (between the two) is in the report; here 0 and 100 (22 s).
TEST(ThreeTankExperiment, SoftConstraintOnH3Fig45) {
  double max_h3[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    controllers::PredictiveParams pc;
    pc.np = 60;
    pc.nc = 59;
    pc.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
    pc.Q_cont = Eigen::MatrixXd::Identity(2, 2);
    pc.R_cont = Eigen::MatrixXd::Identity(2, 2);
    pc.u_min = Eigen::VectorXd::Zero(2);
    pc.u_max = Eigen::VectorXd::Constant(2, 1e-4);
    pc.fallback_u = Eigen::VectorXd::Zero(2);
    pc.algorithm = controllers::QpAlgorithm::kBleic;
    pc.tolerance = 1e-12;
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
