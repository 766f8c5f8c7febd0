#pragma once
// The theorem bounds of a robot scenario: per waypoint move and joint, Theorem 14 on the initial
// box (the first move starts from the scenario's box, each later one from the previous move's
// guaranteed domain |q - w| <= er_M, |q'| <= (5.127), as Proposition 17 does), and the bracket of
// sup |Psi_j| against the assumed Psi_M.
#include <string>
#include <vector>

#include "analysis/common/monitor.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "proofs_check/constrained_smc/csmc_bounds.hpp"
#include "proofs_check/constrained_smc/psi_bound.hpp"

namespace smcv::analysis {

// Per joint and move, the discretization tolerance of each monitored property of simulate()
// (simulation.hpp), from the rate bounds of proofs_check/constrained_smc/sampling_tolerance.hpp.
struct JointTolerances {
  Tolerance constraint, sigma_domain, sigma_rate, er, ydot;
};

struct SegmentBounds {
  std::string from, to;
  std::array<proofs_check::JointBounds, 2> joints;
  std::array<JointTolerances, 2> tolerances;
  double tf_max() const { return std::max(joints[0].tf.hi, joints[1].tf.hi); }
};

struct ScenarioBounds {
  std::vector<core::Hypothesis> hypotheses;   // all segments, all joints, and Psi_M
  std::vector<SegmentBounds> segments;
  proofs_check::PsiBracket psi;
  proofs_check::OperatingBox psi_box;
  bool psi_certified = false;                 // Psi_M >= certified upper bound, both joints
};

ScenarioBounds compute_bounds(const Scenario& s);
// Theorem 14 on every move (segments and their hypotheses), without the bracket of sup |Psi_j|, which
// does not depend on the controller's gains.
ScenarioBounds move_bounds(const Scenario& s);

// Empty when every move's tf (5.121) is within simulation.max_segment_s (a move ends there); else the
// moves whose claims after tf no simulation reaches, and the fix.
std::string short_moves(const Scenario& s, const ScenarioBounds& b);

// Why a claim that held is not certified when psi_certified is false.
inline constexpr const char* kPsiNotCertified =
    "the assumed Psi_M is below the certified upper end of sup |Psi_j| over the operating box (5.156): raise Psi_M to it";

// The tolerances of one Algorithm-3 channel with bound (5.151) at dt (a robot joint, the SISO loop).
JointTolerances channel_tolerances(const controllers::CsmcParams& p, const controllers::QuadraticBound& bound,
                                   const proofs_check::JointBounds& jb, double dt);
// The tolerances of one joint and move at the scenario's dt.
JointTolerances joint_tolerances(const Scenario& s, int j, const proofs_check::JointBounds& jb);

// Every tolerance of the scenario that is not meaningful at its dt (Tolerance::meaningful), one line
// each naming the move, joint, property, tolerance and bound; empty if all are.
std::vector<std::string> coarse_tolerances(const ScenarioBounds& b);

// The applicability of Psi_M (5.34), (5.156) and Gamma (5.157) for the scenario's payload and
// friction ranges with |q_j'| <= qdot_max (the largest constraint bound).
struct PsiCheck {
  std::vector<core::Hypothesis> hypotheses;
  proofs_check::PsiBracket bracket;
  proofs_check::OperatingBox box;
  bool certified = false;
};
PsiCheck psi_check(const Scenario& s, double qdot_max);

// One text line per joint: the bracket of sup |Psi_j|, the assumed Psi_M, and "NOT certified" for a
// joint whose certified upper end exceeds its Psi_M (the robot and safety studies print it).
std::string psi_lines(const Scenario& s, const proofs_check::PsiBracket& psi);

}  // namespace smcv::analysis
