#pragma once
// The constrained SMC of Section 5.1.2-5.1.3, written once for every scalar type it runs on (double
// in Csmc::step and the theorem calculators, SIMD lanes in the batched campaign kernels, certified
// intervals in the SISO reachability; see core/math.hpp): the closed-form pieces and Algorithms 2 and 3
// of one channel.
#include <array>
#include <numbers>

#include "controllers/constrained_smc/csmc_params.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

// The two powers of er the law needs, from one pow: |er|^gamma sgn(er) of (5.39) and
// max(|er|, er_floor)^(gamma-1) of the gain below; above the floor |er|^gamma = |er| |er|^(gamma-1).
// Intervals take both directly (|er| g loses to the dependency problem on a set).
template <class T>
struct TerminalPowers {
  T signed_pow;   // |er|^gamma sgn(er)
  T gain_pow;     // max(|er|, er_floor)^(gamma - 1)
};
template <class T>
TerminalPowers<T> terminal_powers(const T& er, double gamma, double er_floor) {
  const T a = core::abs(er);
  const T g = core::pow_positive(core::max(a, T(er_floor)), T(gamma - 1.0));   // er_floor > 0 (check)
  if constexpr (core::SetValued<T>) {
    return {core::signed_pow(er, gamma), g};
  } else {
    T sp = core::copysign(a * g, er);
    const auto tiny = a < T(er_floor);
    if (core::any(tiny)) sp = core::select(tiny, core::signed_pow(er, gamma), sp);
    return {sp, g};
  }
}

// sigma_r = -er' - alpha er - beta |er|^gamma sgn(er), with er' = -y_r' (5.39), (5.40).
template <class T>
T sigma_r(const T& er, const T& ydot, double alpha, double beta, const TerminalPowers<T>& pw) {
  return ydot - T(alpha) * er - T(beta) * pw.signed_pow;
}
inline double sigma_r(double er, double ydot, double alpha, double beta, double gamma) {
  return ydot - alpha * er - beta * core::signed_pow(er, gamma);
}

// sigma_ci = -eta_ci + s_ci y_r' (5.35), s_c1 = +1, s_c2 = -1 (5.31)-(5.32).
template <class T>
T sigma_c(double s, const T& ydot, const T& eta) { return -eta + T(s) * ydot; }

// alpha + beta gamma |er|^(gamma-1), the factor of |y_r'| in (5.46), (5.53), (5.56), (5.57).
template <class T>
T terminal_gain(const CsmcParams& p, double alpha, const TerminalPowers<T>& pw) {
  return T(alpha) + T(p.beta * p.gamma) * pw.gain_pow;
}
inline double terminal_gain(const CsmcParams& p, double er) {
  return terminal_gain(p, alpha(p), terminal_powers(er, p.gamma, p.er_floor));
}

// (mu + Psi_M sqrt2) / (Gamma_m sqrt2), the constant part of every reaching law.
inline double reaching_constant(const CsmcParams& p, double mu) {
  return (mu + p.Psi_M * std::numbers::sqrt2) / (p.Gamma_m * std::numbers::sqrt2);
}

// Reaching law of sigma_r with switching function `s` = sgn(sigma_r) (5.46) or
// sat(sigma_r / eps_r) (5.56); the branch is chosen by y_r' sgn(sigma_r).
template <class T>
T reaching_r(const CsmcParams& p, const T& s, const T& sigma, const T& ydot, const T& gain) {
  const T k(reaching_constant(p, p.mu_r));
  const T speed = core::abs(ydot);
  return core::select(ydot * core::sgn(sigma) >= T(0.0), -s * (k + gain / T(p.Gamma_m) * speed),
                      -s * (k - gain / T(p.Gamma_M) * speed));
}

// Ideal constraint law (5.54) of constraint i (0: c1, 1: c2) on its branch sigma_ci > 0, where
// sgn(sigma_ci) = 1.
template <class T>
T reaching_c_ideal(const CsmcParams& p, int i, double s_ci, const T& eta_dot, const T& ydot, const T& gain) {
  return -T(s_ci) *
         (T(reaching_constant(p, p.mu_c[i])) + core::abs(eta_dot) / T(p.Gamma_m) + gain / T(p.Gamma_m) * core::abs(ydot));
}

// Smoothed constraint law (5.57) of constraint i, built on the smoothed u*_r of (5.56):
// u*_r - s (K + |eta'|/Gamma_m + s u*_r + gain |y'|/Gamma_m) with s = s_ci sat(sigma_ci / eps_ci), written
// u*_r (1 - s^2) - s (K + ...), where s appears once in each term (an interval evaluation stays tight).
// It is taken where sigma_ci > 0 (core::where_positive).
template <class T>
T reaching_c_smoothed(const CsmcParams& p, int i, double s_ci, const T& sigma_ci, const T& eta_dot, const T& ydot,
                      const T& gain, const T& u_r_star) {
  const T s = T(s_ci) * core::sat(core::where_positive(sigma_ci) / T(p.eps_c[i]));
  return u_r_star * (T(1.0) - core::square(s)) -
         s * (T(reaching_constant(p, p.mu_c[i])) + core::abs(eta_dot) / T(p.Gamma_m) + gain / T(p.Gamma_m) * core::abs(ydot));
}

// One step of Algorithm 2 (ideal: sgn, (5.46), (5.54)) or Algorithm 3 (practical: sat, (5.56),
// (5.57)) on one channel: the control u and the sliding variables. The branch of constraint i is taken
// where sigma_ci > 0 (s_ci y' > eta_ci); where both are, the second wins, as the algorithms list them.
template <class T>
struct CsmcStep {
  T u, sigma_r;
  std::array<T, 2> sigma_c;
};
// `pw` = terminal_powers(er, p.gamma, p.er_floor), given by a caller that has it already (the batched
// kernels compute it a step ahead, from the positions alone).
template <class T>
CsmcStep<T> constrained_law(const CsmcParams& p, double alpha, bool ideal, const T& er, const T& ydot,
                            const std::array<T, 2>& eta, const std::array<T, 2>& eta_dot, const TerminalPowers<T>& pw) {
  constexpr double s_c[2] = {+1.0, -1.0};
  CsmcStep<T> out{T(0.0), sigma_r(er, ydot, alpha, p.beta, pw), {sigma_c(s_c[0], ydot, eta[0]), sigma_c(s_c[1], ydot, eta[1])}};
  const T gain = terminal_gain(p, alpha, pw);
  const T switching = ideal ? core::sgn(out.sigma_r) : core::sat(out.sigma_r / T(p.eps_r));
  const T u_r = reaching_r(p, switching, out.sigma_r, ydot, gain);   // (5.46) or (5.56)
  out.u = u_r;
  for (int i = 0; i < 2; ++i) {
    const auto active = out.sigma_c[i] > T(0.0);
    if (!core::any(active)) continue;
    out.u = core::select(active,
                         ideal ? reaching_c_ideal(p, i, s_c[i], eta_dot[i], ydot, gain)                                 // (5.54)
                               : reaching_c_smoothed(p, i, s_c[i], out.sigma_c[i], eta_dot[i], ydot, gain, u_r),   // (5.57)
                         out.u);
  }
  return out;
}
template <class T>
CsmcStep<T> constrained_law(const CsmcParams& p, double alpha, bool ideal, const T& er, const T& ydot,
                            const std::array<T, 2>& eta, const std::array<T, 2>& eta_dot) {
  return constrained_law(p, alpha, ideal, er, ydot, eta, eta_dot, terminal_powers(er, p.gamma, p.er_floor));
}

}  // namespace smcv::controllers
