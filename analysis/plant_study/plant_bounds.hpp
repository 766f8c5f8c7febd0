#pragma once
// The uncertainty terms of (5.33)-(5.34) for a user's plant over its operating box and parameter box,
// each as a bracket (proofs_check/plant/supremum_bracket.hpp: a value the plant takes, a certified
// bound): sup |Psi|, inf Gamma, sup Gamma, and sup |L_g h| (zero: the relative degree is two); and the
// enclosure of (er, y') = (w - h, L_f h) over the box of initial states.
#include <array>
#include <vector>

#include "analysis/plant_study/plant_model.hpp"
#include "proofs_check/constrained_smc/csmc_bounds.hpp"
#include "proofs_check/constrained_smc/csmc_enclosure.hpp"
#include "proofs_check/plant/supremum_bracket.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"

namespace smcv::analysis {

using BoxRanges = std::vector<std::array<double, 2>>;

struct PlantBracket {
  proofs_check::SupremumBracket psi;         // of |Psi|
  proofs_check::SupremumBracket gamma_max;   // of Gamma
  proofs_check::SupremumBracket gamma_min;   // of -Gamma: inf Gamma in [-certified, -attained]
  proofs_check::SupremumBracket lg_h;        // of |L_g h|
  // (5.34) certified: |Psi| <= Psi_M, Gamma_m <= Gamma <= Gamma_M on the boxes.
  proofs_check::PlantBounds certified() const { return {psi.certified, -gamma_min.certified, gamma_max.certified}; }
};

// Over states x parameters (the point's first coordinates are the states).
PlantBracket plant_bracket(const PlantModel& m, const BoxRanges& states, const BoxRanges& parameters,
                           unsigned long long seed);

// The enclosure of (w - h, L_f h) over the start box x the parameter box: the initial set of Corollary 15.
proofs_check::InitialSet initial_enclosure(const PlantModel& m, double w, const BoxRanges& start, const BoxRanges& parameters);

// A certified bound of |u| of Algorithm 2 or 3 (`loop`'s law) over the states a run can visit while it
// stays in the operating box and keeps the constraint within its tolerance: er in [er_lo, er_hi] (w - h
// over the boxes) and |y_r'| <= l(er) + tolerance (Theorem 8), paved into er_cells x ydot_cells boxes,
// each enclosed by proofs_check::LoopEnclosure::control. +inf when an enclosure is unbounded.
double input_bound(const SisoScenario& loop, double tolerance, double er_lo, double er_hi, int er_cells = 400, int ydot_cells = 40);

// The range of er = w - h over the operating box x the parameter box (an enclosure).
std::array<double, 2> error_range(const PlantModel& m, double w, const BoxRanges& parameters);

}  // namespace smcv::analysis
