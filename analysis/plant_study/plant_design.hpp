#pragma once
// Gain synthesis for Algorithms 2-3 on a user's plant: `design` searches the controller's mu_r, mu_c,
// mu_alpha and beta (gain_design.hpp's box) with NLopt (gain_search.hpp) for the smallest certified
// upper end of tf (5.121) or er_M (5.118). Every candidate is checked by the calculators, never
// assumed: the law's rules (5.37)-(5.57), Theorems 8-14 and Corollary 15's hypotheses, the start box in
// the domain of attraction, every check's tolerance meaningful at the scenario's dt and the horizon
// reaching tf. The input limit cannot be certified a priori (the bound of plant_bounds.hpp's
// input_bound is far above what runs use), so the best candidates are confirmed, in order, by a seeded
// campaign whose runs fail their assumptions when |u| exceeds the limit: the first whose campaign
// passes is the design, its limit checked by runs, not certified.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/gain_search.hpp"
#include "analysis/plant_study/plant_campaign.hpp"
#include "analysis/studies/constrained_smc/gain_design.hpp"

namespace smcv::analysis {

struct DesignCandidate {
  controllers::CsmcParams params;
  double objective = 0;          // the certified upper end of the minimized bound [s or y]
  proofs_check::JointBounds bounds;
};

struct DesignResult {
  DesignCandidate start;         // the scenario's own parameters
  DesignCandidate best;          // the confirmed design (== start when none was confirmed)
  GainSearch search;             // found, evaluations, feasible, the confirmation and the rejected
};

// Throws core::InvalidParameter for a relay scenario, an unknown `minimize` or a budget outside [1, 100000].
DesignResult design_plant(const PlantModel& m, const PlantScenario& s, const DesignOptions& o);

}  // namespace smcv::analysis
