#pragma once
// Scenarios of the relative-degree-two SISO family of Section 5.1.2 (`kind: siso_csmc`, format in
// scenarios/README.md): y'' = Psi + Gamma u (5.33) with the uncertainty bounds of (5.34), the
// constraint bound (5.151) on y' (5.31)-(5.32), Algorithm 2 or 3 with its parameters, a box of
// initial states, the sampled loop (Euler at dt) and the settings of its campaign, falsification and
// reachability analysis.
#include <string>

#include "analysis/common/scenario_schema.hpp"
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_params.hpp"
#include "proofs_check/constrained_smc/csmc_bounds.hpp"
#include "proofs_check/constrained_smc/csmc_enclosure.hpp"

namespace smcv::analysis {

struct SisoScenario {
  std::string name, description;
  controllers::CsmcParams params;          // Table 5.3 names; Psi_M, Gamma_m, Gamma_M are what the law assumes
  bool ideal = false;                      // Algorithm 2 (ideal) or 3 (practical)
  controllers::QuadraticBound bound;       // l_c1 = l_c2 (5.151); a_c = 0 is a constant bound
  double mu_e_fraction = 0.01;             // mu_e = fraction eta_m sqrt2 (5.102)
  proofs_check::InitialSet initial;        // box of (er, y') at t0 = 0, w = 0
  proofs_check::PlantBounds plant;         // what the plant does: |Psi| <= plant.Psi_M, ...; within (5.34) unless a test breaks it
  double dt = 0;                           // sampling time
  long long steps = 0;                     // horizon in sampling steps
  int hold_steps = 1;                      // a drawn disturbance holds Psi and Gamma this many steps
  unsigned long long seed = 1;             // campaign.seed
  int segments = 4;                        // falsify: piecewise-constant disturbance levels searched
  long long reach_steps = 0;               // reach: horizon in sampling steps
  double cell_er = 0, cell_ydot = 0;       // reach: grid of the paving
  int split = 4;                           // reach: each cell mapped as split x split sub-boxes
  int snap_every = 1;                      // reach: steps a sub-box is mapped as a box before the grid covers it
  long long max_boxes = 0;                 // reach: cells one step may hold
  // reach: the plant evolves continuously between samples under the held input (a user's plant,
  // csmc_enclosure.hpp), not by the family's Euler map; no counterexample of the family is sought.
  bool held_input = false;
};

// Unknown or missing keys, NaN, non-positive widths, a plant beyond the controller's (5.34) without
// `allow_unsafe`: core::InvalidParameter naming the field.
const schema::Section& siso_csmc_schema();

// The law's keys (Algorithm 2 or 3, Table 5.3 names, mu_e_fraction) and the bound's (5.151), declared
// once for every scenario of a relative-degree-two channel (this study's and the plant studies'), and
// their reader into s.ideal, s.params, s.mu_e_fraction and s.bound.
std::vector<schema::Field> channel_controller_fields();
std::vector<schema::Field> channel_constraint_fields();
void read_channel_law(const schema::Reader& controller, const schema::Reader& constraints, SisoScenario& s);
// The `reach:` block's keys (the paving of reach.hpp) and their reader into s.reach_steps ... s.max_boxes.
std::vector<schema::Field> reach_fields();
void read_reach(const schema::Reader& reach, SisoScenario& s);
SisoScenario load_siso_scenario(const std::string& path, bool allow_unsafe = false);

// The plant's bounds inside the law's (5.34): |Psi| <= Psi_M, [Gamma_m, Gamma_M] within the law's.
std::vector<core::Hypothesis> plant_hypotheses(const SisoScenario& s);

// The negative control of falsify and reach: the controller designed for a plant `divisor` times
// stronger (its Gamma_m and Gamma_M multiplied, so every gain of (5.46)-(5.57) is divided by it and
// every structural rule still holds), the plant and the claims left as they are.
SisoScenario undersized_gain(const SisoScenario& s, double divisor);

// The bounds problem of Theorem 14 / Corollary 15 for the scenario.
proofs_check::JointProblem siso_problem(const SisoScenario& s);

}  // namespace smcv::analysis
