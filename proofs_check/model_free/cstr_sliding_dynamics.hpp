#pragma once
// The CSTR's sliding-variable dynamics of Section 4.2.3 for a constant reference (z_ref' = z_ref'' = 0
// between the steps of (4.94)): with h(x) = x1, sigma = e' + lambda e (4.82), e = z_ref - x1,
//   sigma' = v(x) + m(x) u                                                    (4.84)
//   v(x) = -L_f~^2 h(x) - lambda L_f~ h(x),   m(x) = -L_g L_f~ h(x)          (4.85)-(4.86)
//   L_f~ h = f~1,  L_f~^2 h = df~1/dx1 f~1 + df~1/dx2 f~2,  L_g L_f~ h = df~1/dx2 g2   (4.79)-(4.81)
// from the drift f~ and gain g of (4.76) (plants/cstr.hpp), and the Jacobian entry
//   dPhi2/dx2 = df~1/dx2 = -k0 x1 E/(R x2^2) exp(-E/(R x2))                   (4.92)-(4.93)
// whose sign decides (4.87) and the rank of dPhi/dx. Written once for a scalar type T: double for
// the loop's monitors, numerics::Interval for the enclosures (exp enclosed outward). The model's
// time unit is the minute; `per_minute` is the controller's time units per minute (1: minutes, 60:
// seconds), so that v and m are the derivatives of sigma in the controller's time (lambda per that unit).
// (4.80) is printed with a grouping that does not follow from (4.76); these are the Lie derivatives
// of (4.76) themselves, checked against finite differences of the plant in tests/.
#include <cmath>

#include "plants/cstr.hpp"
#include "proofs_check/common/certified.hpp"

namespace smcv::proofs_check {

inline double exp_of(double x) { return std::exp(x); }
inline Interval exp_of(const Interval& x) { return Interval(down(std::exp(x.lower())), up(std::exp(x.upper()))); }

template <class T>
struct CstrSliding {
  T v, m, dphi2_dx2, z_dd_free;   // v(x), m(x), (4.93)'s entry, L_f~^2 h (z'' with u = 0)
  T f1, f2;                       // the drift f~(x) of (4.76) [per minute]
};

template <class T>
CstrSliding<T> cstr_sliding(const plants::CstrParams& p, const T& x1, const T& x2, double lambda, double per_minute = 1) {
  const T k = p.k0 * exp_of(-p.E_R / x2);
  const double rc = p.rho * p.Cp, g2 = p.UA / (p.V * rc);
  const T f1 = p.q / p.V * (p.CAf - x1) - k * x1;
  const T f2 = p.q / p.V * (p.Tf - x2) + p.minus_dH * k * x1 / rc + g2 * (p.Teq_c - x2);
  const T d11 = -p.q / p.V - k;
  const T d12 = -(x1 * k * p.E_R) / (x2 * x2);
  const T lf2 = d11 * f1 + d12 * f2;
  const double c = per_minute, c2 = per_minute * per_minute;
  return {-lf2 / c2 - lambda * f1 / c, -(d12 * g2) / c2, d12 / c, lf2 / c2, f1, f2};
}

}  // namespace smcv::proofs_check
