#pragma once
// The Chapter 2 study's scenario (`kind: sliding_methods`, scenarios/sliding_methods.yaml): the campaign
// seed and the runs per method. Unknown keys are errors.
#include <string>

namespace smcv::analysis {

struct SlidingMethodsScenario {
  std::string name, description;
  unsigned long long seed = 0;
  int runs = 0;
};

SlidingMethodsScenario load_sliding_methods_scenario(const std::string& path);

}  // namespace smcv::analysis
