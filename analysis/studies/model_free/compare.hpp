#pragma once
// `smcverify compare`: every controller of a model-free scenario on the same plant, training and
// references (Section 4.1.3), and the figures of merit of Table 4.2 beside the thesis's values.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/studies/model_free/scenario.hpp"

namespace smcv::analysis {

struct ControllerRun {
  ControllerSpec spec;
  ExperimentResult result;
  double seconds = 0;   // wall time of the run (training included)
};

// Each controller's closed loop, `threads` at a time (deterministic: the result does not depend on
// the thread count); progress lines on stderr.
std::vector<ControllerRun> run_controllers(const ModelFreeScenario& s, int threads, bool progress);

// {kind, scenario, parameters, thesis_reference, controllers: [{name, mean_e2, mean_u2, switchings,
// max_constrained_output?, failed_solves, final_weight_change, thesis?}], identification: {weights,
// regressor, final_weight_change, free_run}}. Units in the keys' documentation (README).
nlohmann::json compare_json(const ModelFreeScenario& s, const std::string& path, const std::vector<ControllerRun>& runs);

}  // namespace smcv::analysis
