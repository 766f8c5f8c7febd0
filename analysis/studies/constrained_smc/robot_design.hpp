#pragma once
// Gain synthesis for the robot's Algorithm 3 (Proposition 16's setting): `design` searches both
// joints' mu_r, mu_c, mu_alpha and beta (gain_design.hpp's box, one factor for both joints) with NLopt
// for the smallest certified upper end of the task's tf (the sum over moves of max_j tf_j (5.121)) or
// er_M (the largest over moves and joints (5.118)). Every candidate is checked by the calculators:
// the law's rules, Theorem 14's hypotheses on every move, every tolerance meaningful at dt and every
// move's tf within simulation.max_segment_s. The torque limit robot.tau_max_Nm is required (without
// one the largest gains would win); no a-priori bound of the computed torque (5.152) is certified, so
// a candidate is screened by one run (the campaign's heaviest payload and largest friction, from rest,
// each move to its first reach of er_M, where the torque peaks) and the best candidates are confirmed,
// in order, by a seeded campaign whose runs fail their assumptions when |tau_j| exceeds the limit: the
// first whose campaign passes is the design.
#include <array>

#include "analysis/common/gain_search.hpp"
#include "analysis/studies/constrained_smc/gain_design.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"

namespace smcv::analysis {

struct RobotDesign {
  std::array<controllers::CsmcParams, 2> start, best;   // the scenario's and the confirmed joints' parameters
  ScenarioBounds start_bounds, best_bounds;
  GainSearch search;
};

// The objective of `b` (tf or er_M, as above).
double design_objective(const ScenarioBounds& b, const std::string& minimize);

// Throws core::InvalidParameter without robot.tau_max_Nm, for an unknown `minimize` or a budget
// outside [1, 100000].
RobotDesign design_robot(const Scenario& s, const DesignOptions& o);

}  // namespace smcv::analysis
