#pragma once
// The relay of Section 2.1.2 (Slotine and Li 1991, Chap. 7.4) on a user's plant, built on its
// relative-degree form: sigma = e' + lambda e with e = y_r - w (2.77)-(2.78), sigma' = Psi + Gamma u +
// lambda y_r' (2.79), the nominal model the plant at its nominal parameters p~: a~ = Psi(x, p~),
// B~ = Gamma(x, p~). The law (2.89)-(2.91) is controllers::MimoRelaySmc with B~ = 1 on the scaled
// input v = Gamma(x, p~) u, so that its uncertainty bounds are those of (2.85)-(2.87):
//   a_M = sup |Psi(x, p) - Psi(x, p~)|,   D = sup |Gamma(x, p) / Gamma(x, p~) - 1| < 1,
// each certified over the operating box x the parameter box (supremum_bracket). What the runs are
// checked against, a priori from the parameters, the boxes and dt:
//   reaching: the first sample with |sigma| <= 2 dt S by t_r = sqrt2 |sigma(0)| / mu (2.84), within dt;
//   sliding: |sigma| <= 2 dt S from then on (the sampled relay overshoots zero by at most dt S),
//     S = a_M + D V + (1 + D) k_M the bound of |sigma'|, V = sup |a~ + lambda y_r'|, k_M of (2.96)-(2.97) at V;
//   convergence: |e| <= 2 (2 dt S) / lambda once t >= t_r + dt + ln(E lambda / (2 dt S)) / lambda, E = sup |e|
//     over the operating box (sigma = e' + lambda e with |sigma| <= 2 dt S).
#include <vector>

#include "analysis/plant_study/plant_simulation.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

struct RelayDesign {
  double lambda = 0, mu = 0, dt = 0;
  std::vector<double> nominal;              // p~
  proofs_check::SupremumBracket a_M, D, V;  // (2.85), (2.87), sup |a~ + rho|
  double k_M = 0;                           // (2.96)-(2.97) at V
  double S = 0;                             // sup |sigma'|
  double band = 0;                          // 2 dt S
  double E = 0;                             // sup |e| over the operating box
  double settle_s = 0;                      // ln(E lambda / band) / lambda
  std::vector<core::Hypothesis> hypotheses; // D < 1 (2.87), the tolerances meaningful at dt
};

// Throws core::InvalidParameter naming the scenario when s has no relay.
RelayDesign relay_design(const PlantModel& m, const PlantScenario& s);

// One run under the relay of `law` (the claimed design, or a variant), checked against `claimed`.
SisoRun simulate_relay(const PlantModel& m, const PlantScenario& s, const RelayDesign& law, const RelayDesign& claimed,
                       const PlantSetup& setup, PlantTrace* trace = nullptr);

// The negative control: the relay's switching gain (2.91) scaled by `factor` (the uncertainty it covers
// shrunk: a_M, D and mu by `factor`), checked against the claimed design.
RelayDesign weakened_relay(const RelayDesign& d, double factor);

}  // namespace smcv::analysis
