#pragma once
// The CSTR study of Section 4.2.3 (`kind: cm_smc`, scenarios/cstr_cm_smc.yaml): plant (Table 3.1,
// the nominal column), x0, the identifier (4.5), (4.17), the predictive controller, Algorithm 1
// (4.89), A-SMC (Appendix C), Huang's adaptation, lambda (4.82), the units the controllers see, the
// timing, the training schedule (4.95), the references (4.94), Theorem 6's boxes, the controllers to
// compare and the thesis's Table 4.3. Unknown keys are errors.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/cm_smc/cstr_experiment.hpp"

namespace smcv::analysis {

struct CmSmcScenario {
  std::string name, description;
  CstrExperiment experiment;
  std::vector<CstrController> controllers;
  nlohmann::json thesis;
};

const schema::Section& cm_smc_schema();
CmSmcScenario load_cm_smc_scenario(const std::string& path);
nlohmann::json cm_smc_parameters(const std::string& path);   // the file's parameters (no names, no thesis)
// What one controller's Table 4.3 row depends on: `parameters` without the controller list, Theorem
// 6's block and the other controllers' own blocks (an SMC keeps only the predictive block's u_max_K).
nlohmann::json cm_smc_row_parameters(const nlohmann::json& parameters, CstrController c);
double cm_smc_steps(const CmSmcScenario& s);                 // fine steps of training and run
// "PC np=20", "CM-SMC", "A-SMC", "Huang-ASMC".
std::string display_name(const CstrExperiment& x, CstrController c);

}  // namespace smcv::analysis
