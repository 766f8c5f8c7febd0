#pragma once
// The filter study of Section 3.5 (`kind: cstr_filters`, scenarios/cstr_filters.yaml): noise (3.104), training models
// (3.95), training input span (3.112), evaluation budgets per filter (Table 3.2), the test protocol
// of Section 3.5.2, and the thesis's values for comparison. Unknown keys are errors.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/cstr_filters/filter_setting.hpp"
#include "core/types.hpp"

namespace smcv::analysis {

struct CstrStudy {
  std::string name, description;
  double sigma_CA = 0.8e-3;       // [mol/l] (3.104)
  double sigma_T = 0.5;           // [K]
  double alt_sigma_CA = 0;        // a second reading of sigma_CA for the scale question (0: none)
  int training_models = 5;        // Training I..V
  double variation_percent = 20;  // rho of (3.95)
  double training_span_min = 60;  // (3.112)
  unsigned long long training_seed = 35;
  std::map<std::string, int> budget{{"EKF", 4000}, {"SVSF", 4500}, {"RF", 1500}, {"CA", 9500}};
  int report_budget = 300;        // evaluations per filter and training model in `smcverify report`
  std::vector<double> test_inputs_K{5, -5};
  double test_span_min = 6;
  int realizations = 100;
  unsigned long long test_seed = 36;
  nlohmann::json thesis;
  struct FixedSet {
    std::string name;
    FilterSetting setting;
  };
  std::vector<FixedSet> evaluate;   // fixed parameter sets also run through the test (e.g. the thesis's)

  core::Mat2 R() const { return core::Vec2(sigma_CA * sigma_CA, sigma_T * sigma_T).asDiagonal(); }
};

const schema::Section& cstr_filters_schema();
CstrStudy load_cstr_study(const std::string& path);

// The same study under the alternative reading of sigma_CA (noise.alt_sigma_CA_mol_l).
CstrStudy with_alt_reading(const CstrStudy& s);

}  // namespace smcv::analysis
