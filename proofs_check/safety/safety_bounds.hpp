#pragma once
// Theorem calculators of Section 5.2.1: the hypotheses of Theorem 19 (5.220)-(5.222), the bounds
// of Theorem 20 (q'_M (5.230), tau (5.232)-(5.236) and the proof's (5.244), the stop-zone size
// condition (5.228), the speed at collision (5.229), er_M (5.236)), the robot-point speed inequality
// (5.262) certified with intervals, and the sizing of b and v_oc,M in both directions.
#include <array>
#include <vector>

#include "controllers/safety/contour_graph.hpp"
#include "controllers/constrained_smc/csmc_params.hpp"
#include "core/records.hpp"

namespace smcv::proofs_check {

struct SafetyProblem {
  std::array<controllers::CsmcParams, 2> joints;   // Table 5.5
  std::array<double, 2> mu_e{};                    // 0 < mu_e,j <= eta_m,j sqrt2 (5.230)
  controllers::ContourLimits contour;              // l_high, l_low, m of (5.198)
  double d1 = 0, d2 = 0;                           // link lengths [m]
  double b = 0;                                    // stop-zone size [m]
  double ro = 0;                                   // obstacle radius [m]
  double v_max = 0;                                // v_oc,M [m/s], (5.196)
  // The contour graph with its disk radius d1 + d2 + b (5.197).
  controllers::ContourGraph graph() const { return controllers::contour_graph(contour, d1, d2, b); }
  double qdot0_max = 0;                            // max_j |q_j'(t0)|, for (5.222)
  bool certify = true;
};

struct SafetyJointBounds {
  core::Certified rho;         // min(mu_r / sqrt2, mu_alpha eta_m), (5.233)
  double sigma_r_domain = 0;   // eps_r + eps_c,M with eps_c,M = eps_c, (5.231)
  core::Certified tau1;        // (5.233)
  core::Certified er_M_star;   // root of (5.235)
  core::Certified er_M;        // root of (5.236)
  core::Certified tau2;        // (5.234)
  core::Certified qdot_M;      // 2 eps_r + 2 eps_c,M + mu_e / sqrt2, (5.230)
};

// sup of v_r / Omega over R, all q2 and |q_j'| <= Omega, bracketed: `lower` is attained, `upper`
// is an interval branch-and-bound bound; (5.262) claims sup <= d1 + 2 d2.
struct PointSpeedBracket {
  double lower = 0, upper = 0, claimed = 0;
  int boxes = 0;
};

struct SafetyBounds {
  std::vector<core::Hypothesis> hypotheses;   // Theorems 19, 20 and the controller's own
  std::array<SafetyJointBounds, 2> joints;
  double eta_dot_bound = 0;          // m v_oc,M >= |d l / dt|, (5.218), (5.266)
  core::Certified qdot_M;            // max_j of (5.230): the design value q'_M
  core::Certified v_collision;       // q'_M (d1 + 2 d2), (5.229)
  core::Certified tau;               // max_j tau1 + max_j tau2, (5.232)
  core::Certified tau_proof;         // max_j (tau1 + tau2), (5.244)
  core::Certified b_required;        // (v_oc,M + l_low (d1 + 2 d2)) tau + r_o, (5.228) with (5.232)
  core::Certified b_required_proof;  // the same with (5.244)
  core::Certified er_M;              // max_j er_M,j, (5.236), (5.239)
  double v_max_admissible = 0;       // largest v_oc,M for this b: (5.228) and (5.220)
  const char* v_max_binding = "";    // which of the two limits it
  bool b_sufficient = false;         // (5.228)
  PointSpeedBracket point_speed;     // (5.262)
};

// (5.262) by interval branch-and-bound over q2 in [-pi, pi], q_j'/Omega in [-1, 1] and the
// position along link 2; stops when upper - lower <= rel_tol * claimed.
PointSpeedBracket point_speed_bracket(double d1, double d2, double rel_tol = 1e-9);

// Everything above. The hypotheses include (5.228) `b >= b_required`; callers that allow an
// undersized zone (the negative control) look at b_sufficient instead of requiring it.
SafetyBounds theorem20(const SafetyProblem& problem);

// The problem's own rules: its contour graph's check(), d1, d2, b, r_o > 0, v_oc,M >= 0, all
// finite; no default is a thesis example (a default-constructed problem fails). Part of theorem20's
// hypotheses.
std::vector<core::Hypothesis> check(const SafetyProblem& problem);

}  // namespace smcv::proofs_check
