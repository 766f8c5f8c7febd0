#pragma once
// Fast terminal sliding mode of Section 2.1.6 (Yu and Zhihong 2002, in the form of Yu et al. 2005)
// for a relative-degree-two output e = y_r - w (2.136)-(2.139):
//   sigma = e' + alpha e + beta |e|^gamma sgn(e),  alpha, beta > 0, 0 < gamma < 1          (2.138)
//   sigma' = Psi + Gamma u, |Psi| <= Psi_M, 0 < Gamma_m <= Gamma <= Gamma_M              (2.140)-(2.141)
// with the first-order relay u = -k sgn(sigma), k >= (Psi_M + eta) / Gamma_m (reaching in at most
// |sigma(t0)| / eta), and on sigma = 0 the error reaches zero in
//   tau = ln((alpha |e(t0)|^(1-gamma) + beta) / beta) / (alpha (1 - gamma))                 (2.142)
// The singular factor |e|^(gamma-1) in sigma' (the known part a loop may cancel) is evaluated at
// max(|e|, e_floor), as Chapter 5's terminal laws do.
#include <vector>

#include "core/records.hpp"

namespace smcv::controllers {

struct FtsmParams {
  double alpha = 0, beta = 0, gamma = 0;   // (2.138)
  double k = 0;                            // relay gain > 0
  double e_floor = 0;                      // > 0, the floor of |e| in |e|^(gamma - 1)
};

// alpha > 0, beta > 0, 0 < gamma < 1 (2.138), k > 0, e_floor > 0.
std::vector<core::Hypothesis> check(const FtsmParams& p);

// sigma of (2.138) and the known part of sigma' (alpha + gamma beta |e|^(gamma-1)) e' of (2.140).
double ftsm_sigma(const FtsmParams& p, double e, double e_dot);
double ftsm_sigma_rate_known(const FtsmParams& p, double e, double e_dot);

// (2.142): the time from e(t0) = e0 to e = 0 on sigma = 0.
double ftsm_convergence_time(const FtsmParams& p, double e0);

// The relay k >= (Psi_M + eta) / Gamma_m reaches sigma = 0 within |sigma0| / eta.
double relay_reaching_time(double sigma0, double eta);

}  // namespace smcv::controllers
