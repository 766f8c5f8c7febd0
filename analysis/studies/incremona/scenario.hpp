#pragma once
// The Section 5.1.1 study's scenario (`kind: incremona`, scenarios/incremona.yaml): the plant bounds
// (5.9), Incremona's gain and box (5.3), (5.10) and the smoothing layer of its drawback, Algorithm 3's
// parameters (Table 5.3 names; Psi_M, Gamma_m, Gamma_M taken from the plant), the comparison's start,
// dt, duration and the moving velocity bound, and the domain-of-attraction campaign. Unknown keys are errors.
#include <string>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/incremona/incremona_runs.hpp"

namespace smcv::analysis {

struct IncremonaScenario {
  std::string name, description;
  controllers::IncremonaParams law;          // delta = 0: the law as stated
  double smoothing_delta = 0;                // the boundary layer of the smoothed variant, > 0
  controllers::CsmcParams algorithm3;
  double dt = 0, t_end = 0, s1_0 = 0, s2_0 = 0;
  double ramp_s2_hi_end = 0, ramp_t0 = 0, ramp_t1 = 0;
  unsigned long long seed = 0;
  int runs = 0;
};

const schema::Section& incremona_schema();
IncremonaScenario load_incremona_scenario(const std::string& path);

// Sampling steps of one run: t_end / dt.
inline double incremona_steps_per_run(const IncremonaScenario& s) { return s.t_end / s.dt; }

}  // namespace smcv::analysis
