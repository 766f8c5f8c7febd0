#pragma once
// Closed-form pieces of the constrained SMC, Section 5.1.2-5.1.3, shared by the controller,
// the theorem calculators and the tests.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/constrained_smc/csmc_params.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

// The two powers of er the law needs, from one pow: |er|^gamma sgn(er) of (5.39) and
// max(|er|, er_floor)^(gamma-1) of the gain below; above the floor |er|^gamma = |er| |er|^(gamma-1).
struct TerminalPowers {
  double signed_pow;   // |er|^gamma sgn(er)
  double gain_pow;     // max(|er|, er_floor)^(gamma - 1)
};
inline TerminalPowers terminal_powers(double er, double gamma, double er_floor) {
  const double a = std::abs(er);
  if (a < er_floor) return {core::signed_pow(er, gamma), std::pow(er_floor, gamma - 1.0)};
  const double g = std::pow(a, gamma - 1.0);
  return {std::copysign(a * g, er), g};
}

// sigma_r = -er' - alpha er - beta |er|^gamma sgn(er), with er' = -y_r' (5.39), (5.40).
inline double sigma_r(double er, double ydot, double alpha, double beta, const TerminalPowers& pw) {
  return ydot - alpha * er - beta * pw.signed_pow;
}
inline double sigma_r(double er, double ydot, double alpha, double beta, double gamma) {
  return ydot - alpha * er - beta * core::signed_pow(er, gamma);
}

// sigma_ci = -eta_ci + s_ci y_r' (5.35), s_c1 = +1, s_c2 = -1 (5.31)-(5.32).
inline double sigma_c(double s, double ydot, double eta) { return -eta + s * ydot; }

// alpha + beta gamma |er|^(gamma-1), the factor of |y_r'| in (5.46), (5.53), (5.56), (5.57).
inline double terminal_gain(const CsmcParams& p, double alpha, const TerminalPowers& pw) {
  return alpha + p.beta * p.gamma * pw.gain_pow;
}
inline double terminal_gain(const CsmcParams& p, double er) {
  return alpha(p) + p.beta * p.gamma * std::pow(std::max(std::abs(er), p.er_floor), p.gamma - 1.0);
}

// (mu + Psi_M sqrt2) / (Gamma_m sqrt2), the constant part of every reaching law.
inline double reaching_constant(const CsmcParams& p, double mu) {
  return (mu + p.Psi_M * std::numbers::sqrt2) / (p.Gamma_m * std::numbers::sqrt2);
}

// Reaching law of sigma_r with switching function `s` = sgn(sigma_r) (5.46) or
// sat(sigma_r / eps_r) (5.56); the branch is chosen by y_r' sgn(sigma_r).
inline double reaching_r(const CsmcParams& p, double s, double sigma, double ydot, double gain) {
  const double k = reaching_constant(p, p.mu_r);
  if (ydot * core::sgn(sigma) >= 0.0) return -s * (k + gain / p.Gamma_m * std::abs(ydot));
  return -s * (k - gain / p.Gamma_M * std::abs(ydot));
}

// Ideal constraint law (5.54) of constraint i (0: c1, 1: c2).
inline double reaching_c_ideal(const CsmcParams& p, int i, double s_ci, double sigma_ci, double eta_dot,
                               double ydot, double gain) {
  return -s_ci * core::sgn(sigma_ci) *
         (reaching_constant(p, p.mu_c[i]) + std::abs(eta_dot) / p.Gamma_m +
          gain / p.Gamma_m * std::abs(ydot));
}

// Smoothed constraint law (5.57) of constraint i, built on the smoothed u*_r of (5.56).
inline double reaching_c_smoothed(const CsmcParams& p, int i, double s_ci, double sigma_ci,
                                  double eta_dot, double ydot, double gain, double u_r_star) {
  const double s = core::sat(sigma_ci / p.eps_c[i]);
  return u_r_star - s_ci * s *
                        (reaching_constant(p, p.mu_c[i]) + std::abs(eta_dot) / p.Gamma_m +
                         s_ci * s * u_r_star + gain / p.Gamma_m * std::abs(ydot));
}

}  // namespace smcv::controllers
