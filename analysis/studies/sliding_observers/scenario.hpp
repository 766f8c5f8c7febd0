#pragma once
// The Section 2.2 study's scenario (`kind: sliding_observers`, scenarios/sliding_observers.yaml): the
// campaign seed, the runs per observer, the named linear plant (A, B, C, M as lists of rows) and the
// linear observers it must admit (each one's existence conditions checked at load, exit 2 naming the
// rank, zero or solver status that failed), and the differentiator's measurement (orders, L, lambda,
// the run length, the sampling steps and noise bounds the exponents are fitted over, the tolerance on a
// fitted exponent). The observers' gains are derived from their conditions (observer_checks.hpp), not
// typed. Unknown keys are errors.
#include <string>
#include <vector>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/sliding_observers/differentiator_accuracy.hpp"
#include "analysis/studies/sliding_observers/observer_checks.hpp"

namespace smcv::analysis {

struct SlidingObserversScenario {
  std::string name, description;
  unsigned long long seed = 0;
  int runs = 0;
  ObservedSystem system;
  std::vector<std::string> observers;   // of utkin, walcott_zak, edwards_spurgeon
  ObserverDesigns designs;              // the named system's observers
  DifferentiatorSetting differentiator;
  double exponent_tolerance = 0;   // |fitted - theory| allowed for a fitted exponent, > 0
};

const schema::Section& sliding_observers_schema();
SlidingObserversScenario load_sliding_observers_scenario(const std::string& path, long long max_steps);

}  // namespace smcv::analysis
