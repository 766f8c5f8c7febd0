#pragma once
// The companion form of a single-input input-affine plant of relative degree n equal to its number of
// states (2.189)-(2.193), by nested Dual numbers (core/dual.hpp), on every scalar type the plant is
// written for (double for the observer, the certified interval type for bounds over boxes):
//   zeta = Phi(x) = (h, L_f h, ..., L_f^(n-1) h)                                        (2.191)
//   the Jacobian d zeta_i / d x_j of Phi                                                  (2.197)
//   zeta_n' = y^(n) = a + b u,  a = L_f^n h,  b = L_g L_f^(n-1) h                          (2.192)
//   L_g L_f^i h, i = 0..n-1: zero for i < n - 1 and b != 0 where the relative degree is n
//   y^(n+1) = d/dt (a + b u) = L_v a + (L_v b) u + b u',  v = f + g u, the quantity whose bound is the
//   differentiator's L (2.184) in the new coordinates.
// L_f^k h(x) is L_f^(k-1) h evaluated at the Dual point x + e f(x), its e-derivative: k nested Duals.
// A directional derivative along v adds one more. relative_degree.hpp is the case n = 2 of these.
//
// `dynamics` is any object of relative_degree.hpp's kind (member templates f(x, p), g(x, p), h(x, p)).
#include <array>
#include <cstddef>
#include <utility>

#include "plants/relative_degree.hpp"

namespace smcv::plants {

// L_f^k h at (x, p).
template <int k, class D, class X, class Q>
auto lie_f_power(const D& dynamics, const X& x, const Q& p) {
  if constexpr (k == 0) {
    return dynamics.h(x, p);
  } else {
    return lie_f_power<k - 1>(dynamics, detail::along(x, dynamics.f(x, p)), detail::constant(p)).d;
  }
}

// The derivative of L_f^k h at (x, p) along the direction v: grad(L_f^k h) . v.
template <int k, class D, class X, class Q>
auto lie_along(const D& dynamics, const X& x, const Q& p, const X& v) {
  return lie_f_power<k>(dynamics, detail::along(x, v), detail::constant(p)).d;
}

// zeta = Phi(x) (2.191), n = the number of states.
template <int n, class D, class T, class Q>
std::array<T, n> lie_coordinates(const D& dynamics, const std::array<T, n>& x, const Q& p) {
  std::array<T, n> zeta;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((zeta[I] = lie_f_power<static_cast<int>(I)>(dynamics, x, p)), ...);
  }(std::make_index_sequence<n>{});
  return zeta;
}

// The Jacobian of Phi (2.197), row i = grad(L_f^i h), as rows of an array.
template <int n, class D, class T, class Q>
std::array<std::array<T, n>, n> lie_jacobian(const D& dynamics, const std::array<T, n>& x, const Q& p) {
  std::array<std::array<T, n>, n> J;
  for (int j = 0; j < n; ++j) {
    std::array<T, n> e;
    e.fill(T(0.0));
    e[static_cast<std::size_t>(j)] = T(1.0);
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((J[I][static_cast<std::size_t>(j)] = lie_along<static_cast<int>(I)>(dynamics, x, p, e)), ...);
    }(std::make_index_sequence<n>{});
  }
  return J;
}

// L_g L_f^i h for i = 0..n-1: where the relative degree is n, every entry but the last is zero and
// the last, b of (2.192), is not.
template <int n, class D, class T, class Q>
std::array<T, n> input_gains(const D& dynamics, const std::array<T, n>& x, const Q& p) {
  const auto g = dynamics.g(x, p);
  std::array<T, n> out;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((out[I] = lie_along<static_cast<int>(I)>(dynamics, x, p, g)), ...);
  }(std::make_index_sequence<n>{});
  return out;
}

template <class T>
struct CompanionTerms {
  T a{}, b{};   // y^(n) = a + b u (2.192)
};

template <int n, class D, class T, class Q>
CompanionTerms<T> companion_terms(const D& dynamics, const std::array<T, n>& x, const Q& p) {
  return {lie_f_power<n>(dynamics, x, p), lie_along<n - 1>(dynamics, x, p, dynamics.g(x, p))};
}

// y^(n+1) at (x, p) for the input u and its rate u_dot: the derivative of a + b u along the forced
// field v = f + g u, plus b u_dot.
template <int n, class D, class T, class Q>
T output_rate(const D& dynamics, const std::array<T, n>& x, const Q& p, const T& u, const T& u_dot) {
  const auto f = dynamics.f(x, p), g = dynamics.g(x, p);
  std::array<T, n> v;
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) v[i] = f[i] + g[i] * u;
  const auto xd = detail::along(x, v);   // x + e v: the Dual point along the forced flow
  const auto pd = detail::constant(p);
  const auto a = lie_f_power<n>(dynamics, xd, pd);
  const auto b = lie_along<n - 1>(dynamics, xd, pd, dynamics.g(xd, pd));
  return a.d + b.d * u + b.v * u_dot;
}

}  // namespace smcv::plants
