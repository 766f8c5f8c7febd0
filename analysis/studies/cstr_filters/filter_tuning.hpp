#pragma once
// The optimization scheme of Section 3.4 / Fig. 3.1 and the test protocol of Section 3.5.2.
// Training: the filter runs on the nominal model against data of a training model (3.95) driven by
// (3.112); the cost (3.96) is the mean over samples of ||x̄_k - x̂_k||^2 (the sum divided by the
// sample count, so that its scale matches Table 3.2); NLopt's ISRES minimizes it. Test: the real
// plant, steps of the test inputs, shared noise realizations, c_error (3.115).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/studies/cstr_filters/scenario.hpp"
#include "plants/cstr.hpp"
#include "plants/cstr_dataset.hpp"

namespace smcv::analysis {

// The filter on the nominal model over d: mean_k ||x_k - x̂_k||^2 for k = 1..n (train) or
// k = 0..n (test, c_error (3.115)). `estimates` (optional) receives x̂_k. A filter that reports lost
// definiteness returns +inf.
double filter_cost(const FilterSetting& f, const plants::CstrDataset& d, const plants::CstrParams& nominal,
                   const core::Mat2& R, bool include_k0, std::vector<core::Vec2>* estimates = nullptr);

// The measurement baseline x̂ = y.
double measurement_cost(const plants::CstrDataset& d, bool include_k0);

struct TrainingResult {
  int training = 0;          // 0-based; the report names them I..V
  FilterKind kind;
  double J = 0;
  int evaluations = 0;
  double seconds = 0;
  long exceedings = 0;       // CA: zeros of Theta over the training run (Table 3.3)
  long exceedings_possible = 0;
  FilterSetting best;
  std::vector<double> best_x;   // the optimizer's coordinates of `best` (what an MPI rank sends back)
  double start_J = -1;       // CA: the cost at its start point (the RF optimum, Theorem 5)
};

struct TestResult {
  double input_K = 0;
  int training = -1;         // -1: the measurement baseline or a fixed set of `evaluate`
  std::string set;           // the `evaluate` entry's name, else empty
  std::string filter;        // EKF, SVSF, CA, Meas
  double mean = 0, var = 0;  // over the realizations; var with 1/(n - 1)
};

struct StudyResult {
  std::vector<TrainingResult> training;
  std::vector<TestResult> test;
  std::vector<plants::CstrParams> training_models;
  int rejected_models = 0;     // draws of (3.95) whose Euler trajectory left the physical range
  double total_training_s = 0;
};

// Training (all filters, all models, in parallel on `threads`) and the test protocol. `budget` > 0
// replaces every per-filter budget. Progress on stderr when `progress`.
StudyResult run_study(const CstrStudy& study, int budget, int threads, bool progress);

nlohmann::json study_json(const CstrStudy& s, const StudyResult& r);

// Theorem 5 on the training rows of study_json: on each model the CA search starts at (iota_bar = 0,
// psi = the RF optimum), where the combined filter is the reformulated SVSF (3.100), so its cost there
// must equal J_RF (relative 1e-12); a CA implementation that does not reduce to RF fails. (That the
// search ends at or below its start holds by construction and proves nothing.) Also every tuned filter
// must have a finite cost. One message per failure.
std::vector<std::string> study_check_failures(const nlohmann::json& training_rows);
bool start_reproduces_rf(double start_J, double rf_J);

// The thesis's names of the training models: I, II, ... (0-based index).
std::string training_name(int j);

}  // namespace smcv::analysis
