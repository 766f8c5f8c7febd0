#pragma once
// A priori rate bounds of one Algorithm-3 channel in the sampled-data loop, and the discretization
// tolerances built on them: what one sampling interval dt can change in a monitored quantity,
// computed from the parameters and the certified bounds before any run (never from what a run did).
//
// With y'' = Gamma nu + Psi (5.33)-(5.34) and sigma_r' = y_r'' + g(e) y_r' where g is the terminal
// gain alpha + beta gamma |e|^(gamma-1) of (5.46) (evaluated at max(|e|, er_floor) as the controller
// does), every bound is a function of S = sup g(e) |y_r'| over the states a regime allows:
//   U_r = k_r + S / Gamma_m                              |u_r| of (5.46), (5.56)
//   U_c = U_r + k_c + eta'_M / Gamma_m + S / Gamma_m     |u_c| of (5.54), (5.57)
//   nu_M = U_c if a constraint branch can be active, else U_r;   y''_M = Gamma_M nu_M + Psi_M
//   |sigma_r'| <= Gamma_M k_r + Psi_M + (Gamma_M/Gamma_m - 1) S     tracking, |sigma_r| >= eps_r
//   |sigma_r'| <= Gamma_M k_r + Psi_M + max(1, Gamma_M/Gamma_m - 1) S   tracking, inside eps_r
//   |sigma_r'| <= Gamma_M U_c + Psi_M + S                            a constraint branch active
// where k = (mu + Psi_M sqrt2) / (Gamma_m sqrt2). The tracking cases use the cancellation the law is
// built on: (5.46) removes g y' from sigma_r' up to the Gamma mismatch.
#include <functional>

#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_params.hpp"

namespace smcv::proofs_check {

// sup over er_floor <= |e| <= e_max of g(e) cap(|e|), for a nondecreasing cap. g decreases in |e|, so
// each cell [e_lo, e_hi] of a geometric grid is bounded by g(e_lo) cap(e_hi): an upper bound, tight to
// the grid ratio.
double gain_speed_sup(const controllers::CsmcParams& p, double e_max, const std::function<double(double)>& cap);

// The state set of one monitored property: S, the bound of |eta'| there, whether a constraint
// branch (5.54)/(5.57) can be active, and whether |sigma_r| >= eps_r holds throughout.
struct Regime {
  double gain_speed = 0;
  double eta_dot = 0;
  bool constraint_branch = true;
  bool outside_layer = false;
};

struct LawRates {
  double nu_M = 0;          // sup |nu|
  double ydd_M = 0;         // sup |y''| = Gamma_M nu_M + Psi_M
  double sigma_r_dot_M = 0; // sup |sigma_r'|
};

LawRates law_rates(const controllers::CsmcParams& p, const Regime& r);

// The regimes of Section 5.1.5 for one joint of the quadratic bound (5.151), |eta'| <= eta_dot_sup:
//   sigma_r band   |y'| <= l(e) and |y' - alpha |e| - beta |e|^gamma| <= D = eps_r + eps_c,M (5.95):
//                  |y'| <= min(l(e), D + alpha |e| + beta |e|^gamma) up to the error where the
//                  manifold leaves l by D, empty beyond; a constant bound (a_c = 0, b_c = c_c)
//                  stands for any l <= c_c (the contour graph)
//   bounded speed  |y'| <= ydot_bound, any error: after tf (5.127) and during a stop (5.238); a
//                  constraint branch only if ydot_bound > b_c - eps_c (the smallest eta_ci)
// On the whole constraint set |y'| <= l(e) instead, S would be g(er_floor) b_c (183 rad/s^2 for
// Table 5.3): the singular gain near e = 0, not the loop, would set every tolerance.
Regime domain_regime(const controllers::CsmcParams& p, const controllers::QuadraticBound& b,
                     double eta_dot_sup, double sigma_r_domain);
Regime bounded_speed_regime(const controllers::CsmcParams& p, const controllers::QuadraticBound& b,
                       double eta_dot_sup, double ydot_bound);

}  // namespace smcv::proofs_check
