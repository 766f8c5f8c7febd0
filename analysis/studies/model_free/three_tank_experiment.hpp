#pragma once
// The three-tank experiment of Section 4.1.3: the local model (4.5) is trained for training_s with
// the input (4.51) from empty tanks, then the min-LS controller (4.28) tracks the references
// (4.52)-(4.53) for run_s from empty tanks again, the model still adapting online; Euler at Ts, the
// inflows limited by (4.50). The figures of merit of Table 4.2 are means over the run's N samples:
// mean u^2 = sum |u_k|^2 / N [m^6/s^2] and mean e^2 = sum |z_ref,k - L y_k|^2 / N [m^2].
#include <vector>

#include <Eigen/Core>

#include "controllers/model_free/predictive.hpp"
#include "estimators/narx/narx_identifier.hpp"
#include "plants/three_tank.hpp"

namespace smcv::analysis {

// (4.51) says Q1 = Q2 = 2e-5 cos(2 pi t / 1000) + 8e-5 "if t mod 333 is even", 0 otherwise. Read with
// t in whole seconds, the pumps alternate every sample; read as the parity of the 333 s block
// (floor(t / 333)), they run for 333 s and stop for 333 s.
enum class TrainingReading { kEverySecond, kBlocksOf333s };

struct ThreeTankExperiment {
  plants::ThreeTankParams plant;
  estimators::NarxShape shape;
  estimators::NarxKalmanParams kalman;
  Eigen::MatrixXd L;                 // z = L y (4.22): h1, h2
  double rank_tolerance = 0;         // of the min-LS SVD (4.26)
  double Ts = 0;                     // [s]
  double training_s = 0;             // [s]
  double run_s = 0;                  // [s]
  TrainingReading reading = TrainingReading::kEverySecond;
};

struct ExperimentResult {
  double mean_u2 = 0;                // [m^6/s^2]
  double mean_e2 = 0;                // [m^2]
  double final_weight_change = 0;    // ||Delta Z|| (4.54) of the last update
  bool identifier_healthy = true;
  int failed_solves = 0;             // predictive controller: steps that used the fallback input
  double max_h3 = 0;                 // [m], the level constrained by (4.55) in the constrained problem
  std::vector<double> t, h1, h2, h3; // the run, every sample: time [s] and the levels [m]
};

// (4.51) at time t [s].
double training_inflow(double t, TrainingReading reading);
// (4.52)-(4.53): (h1_ref, h2_ref) [m] at time t [s].
Eigen::Vector2d three_tank_reference(double t);

// The run with the min-LS controller (4.28), or with the predictive controller (4.40) of `pc`.
ExperimentResult run_min_ls(const ThreeTankExperiment& x);
ExperimentResult run_predictive(const ThreeTankExperiment& x, const controllers::PredictiveParams& pc);

}  // namespace smcv::analysis
