#pragma once
// The Section 2.2 study's scenario (`kind: sliding_observers`, scenarios/sliding_observers.yaml): the
// campaign seed, the runs per observer, and the differentiator's measurement (L, the run length, the
// sampling steps and noise bounds the exponents are fitted over, the tolerance on a fitted exponent).
// The observers' gains are derived from their conditions (observer_checks.hpp), not typed. Unknown
// keys are errors.
#include <string>

#include "analysis/studies/sliding_observers/differentiator_accuracy.hpp"

namespace smcv::analysis {

struct SlidingObserversScenario {
  std::string name, description;
  unsigned long long seed = 0;
  int runs = 0;
  DifferentiatorSetting differentiator;
  double exponent_tolerance = 0;   // |fitted - theory| allowed for a fitted exponent, > 0
};

SlidingObserversScenario load_sliding_observers_scenario(const std::string& path, long long max_steps);

}  // namespace smcv::analysis
