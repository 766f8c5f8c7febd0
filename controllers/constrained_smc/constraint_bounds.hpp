#pragma once
// Bounds l_ci(t) of the velocity constraints and the auxiliary functions eta_ci built on them.
#include <algorithm>
#include <vector>

#include "core/math.hpp"
#include "core/records.hpp"

namespace smcv::controllers {

// Quadratic-in-error bound (5.151): l = min(a_c e^2 + b_c, c_c), e = w - q, 0 < b_c <= c_c.
// A constant bound L is the special case a_c = 0, b_c = c_c = L.
// No default is a thesis example: a default-constructed bound fails check().
struct QuadraticBound {
  double a_c = 0;                    // [1/(s rad)], >= 0 (Section 5.1.5 uses 0.6)
  double b_c = 0;                    // [rad/s], l at e = 0, > 0
  double c_c = 0;                    // [rad/s], the cap, >= b_c

  // Generic in the scalar (core/math.hpp): double, SIMD lanes in the batched kernels, intervals in reach.
  template <class T>
  T phi(const T& e) const { return T(a_c) * core::square(e) + T(b_c); }
  template <class T>
  T value(const T& e) const { return core::min(phi(e), T(c_c)); }
  // d l / dt along q' (5.166)-(5.167): dphi/dq q' = -2 a_c (w - q) q' while phi <= c_c, else 0.
  template <class T>
  T rate(const T& e, const T& qdot) const { return core::select(phi(e) <= T(c_c), T(-2.0 * a_c) * e * qdot, T(0.0)); }
  double max_value() const { return c_c; }
  double min_value() const { return b_c; }
};

// a_c >= 0, 0 < b_c <= c_c, all finite (5.151); each rule with its field name.
std::vector<core::Hypothesis> check(const QuadraticBound& b);

// eta_ci = l_ci - eps_ci (5.165); its derivative equals that of l_ci.
template <class T>
T eta_from_bound(const T& l, double eps_c) { return l - T(eps_c); }

}  // namespace smcv::controllers
