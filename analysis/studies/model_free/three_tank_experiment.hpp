#pragma once
// The three-tank experiment of Section 4.1.3: the local model (4.5) is trained for training_s with
// the input (4.51) from empty tanks, then the min-LS controller (4.28) tracks the references
// (4.52)-(4.53) for run_s from empty tanks again, the model still adapting online; Euler at Ts, the
// inflows limited by (4.50). The figures of merit of Table 4.2 are means over the run's N samples:
// mean u^2 = sum |u_k|^2 / N [m^6/s^2] and mean e^2 = sum |z_ref,k - L y_k|^2 / N [m^2], with the
// samples t_k = 0, Ts, ..., run_s (N = run_s / Ts + 1, the thesis's t = 0 ... 1500) or, the other
// reading, the N = run_s / Ts samples after each step (e_k+1 = z_ref,k+1 - L y_k+1).
//
// The predictive controller's augmented state (4.36) carries z_ref,k, as printed; the other reading
// holds z_ref,k+1 over the horizon (the reference min-LS (4.28) steers y_k+1 to).
//
// The free-run test of Fig. 4.4a: at free_run_start_s of the run the weights are frozen and the model
// is fed its own outputs (with the inputs the loop applied) for free_run_span_s; the prediction error
// is against the plant's levels over the same span.
#include <vector>

#include <Eigen/Core>

#include "controllers/model_free/predictive.hpp"
#include "core/types.hpp"
#include "estimators/narx/narx_identifier.hpp"
#include "plants/three_tank.hpp"

namespace smcv::analysis {

// (4.51) says Q1 = Q2 = 2e-5 cos(2 pi t / 1000) + 8e-5 "if t mod 333 is even", 0 otherwise. Read with
// t in whole seconds, the pumps alternate every sample; read as the parity of the 333 s block
// (floor(t / 333)), they run for 333 s and stop for 333 s.
enum class TrainingReading { kEverySecond, kBlocksOf333s };

// Which samples Table 4.2's means run over (see above).
enum class RunSamples { kZeroToEnd, kAfterEachStep };
// The reference in the predictive controller's augmented state (4.36).
enum class PredictiveReference { kCurrent, kNext };

struct ThreeTankExperiment {
  plants::ThreeTankParams plant;
  plants::NarxShape shape;
  estimators::NarxKalmanParams kalman;
  Eigen::MatrixXd L;                 // z = L y (4.22): h1, h2
  double rank_tolerance = 0;         // of the min-LS SVD (4.26)
  double Ts = 0;                     // [s]
  double training_s = 0;             // [s]
  double run_s = 0;                  // [s]
  TrainingReading reading = TrainingReading::kEverySecond;
  RunSamples samples = RunSamples::kZeroToEnd;
  PredictiveReference pc_reference = PredictiveReference::kCurrent;
  double free_run_start_s = 0;       // [s] into the run; span 0: no free-run test
  double free_run_span_s = 0;        // [s]
};

struct FreeRun {
  std::vector<double> t;                     // [s], the run's time
  std::vector<core::Vec3> predicted, plant;  // levels [m]
  double rms_error = 0;                      // sqrt(mean |h_pred - h|^2) over the span [m]
  double max_error = 0;                      // max |h_pred - h|_inf [m]
};

struct ExperimentResult {
  double mean_u2 = 0;                // [m^6/s^2]
  double mean_e2 = 0;                // [m^2]
  double final_weight_change = 0;    // ||Delta Z|| (4.54) of the last update
  bool identifier_healthy = true;
  int failed_solves = 0;             // predictive controller: steps that used the fallback input
  double max_h3 = 0;                 // [m], the level constrained by (4.55) in the constrained problem
  int switchings = 0;                // sign changes of the inputs, u_i,k u_i,k-1 < 0, summed over i
  std::vector<double> t, h1, h2, h3; // the run, every sample: time [s] and the levels [m]
  std::vector<double> q1, q2;        // the applied inflows [m^3/s]
  std::vector<double> weight_change; // ||Delta Z_k|| (4.54) of every update of the run
  FreeRun free_run;                  // Fig. 4.4a, when free_run_span_s > 0
};

// (4.51) at time t [s].
double training_inflow(double t, TrainingReading reading);
// (4.52)-(4.53): (h1_ref, h2_ref) [m] at time t [s].
Eigen::Vector2d three_tank_reference(double t);

// The run with the min-LS controller (4.28), or with the predictive controller (4.40) of `pc`.
// (Both as the scenario's readings say: its samples, and the predictive controller's reference.)
ExperimentResult run_min_ls(const ThreeTankExperiment& x);
ExperimentResult run_predictive(const ThreeTankExperiment& x, const controllers::PredictiveParams& pc);

}  // namespace smcv::analysis
