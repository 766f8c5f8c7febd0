#pragma once
// The named examples' estimation errors over time, for `simulate` and the report's log-scale figures:
// the scenario's named plant, the DC motor, under the linear observers it lists (||x^ - x||, an initial error
// of 0.5 per state, a sinusoidal disturbance of amplitude designs.xi_M through M for the last two), the Van der Pol
// oscillator under Barbot's observer (||zeta^ - zeta||) and Levant's differentiator of order 3 on
// sin(0.5 t) + cos(0.5 t) (L = 1 bounds its fourth derivative; max_i |z_i - f^(i)|), Euler at dt.
#include <string>
#include <vector>

#include "analysis/studies/sliding_observers/observer_checks.hpp"

namespace smcv::analysis {

struct ErrorTrace {
  std::string observer;
  double dt = 0;
  std::vector<double> t, error;   // every `record_every`-th sample
};

std::vector<ErrorTrace> named_example_traces(const ObservedSystem& system, const std::vector<std::string>& observers,
                                             const ObserverDesigns& designs, double t_end, int record_every);

}  // namespace smcv::analysis
