#pragma once
// The relative-degree-two form of a single-input plant (2.68)-(2.75), (5.33), by automatic
// differentiation (core/dual.hpp), for every scalar type the plant is written for:
//   y_r = h,  y_r' = L_f h,  L_g h (zero for relative degree two),
//   y_r'' = L_f^2 h + L_g L_f h u = Psi + Gamma u                                  (5.33)
// L_v phi(x) = d/de phi(x + e v(x)) at e = 0 is one directional derivative (a Dual); L_v L_f h is the
// directional derivative along v of L_f h, itself a Dual inside: Dual<Dual<T>>. On the interval type
// each is an enclosure over the box of states and parameters given.
//
// `dynamics` is any object with member templates f(x, p), g(x, p) (the same container as x) and
// h(x, p), x and p std::array or std::vector of the scalar: a C++ plant through StaticPlant<P>, or a
// plant written as expressions (expression_plant.hpp).
#include <array>
#include <vector>

#include "core/dual.hpp"
#include "plants/input_affine_plant.hpp"

namespace smcv::plants {

template <class T>
struct RelativeDegreeForm {
  T y{}, ydot{};      // h and L_f h (5.29)
  T Lg_h{};           // L_g h: zero where the relative degree is two
  T psi{}, gamma{};   // L_f^2 h and L_g L_f h (5.33)
};

// A plant of the concept InputAffinePlant as a dynamics object.
template <InputAffinePlant P>
struct StaticPlant {
  template <class X, class Q>
  auto f(const X& x, const Q& p) const { return P::f(x, p); }
  template <class X, class Q>
  auto g(const X& x, const Q& p) const { return P::g(x, p); }
  template <class X, class Q>
  auto h(const X& x, const Q& p) const { return P::h(x, p); }
};

namespace detail {

template <class T, std::size_t N>
std::array<core::Dual<T>, N> along(const std::array<T, N>& x, const std::array<T, N>& v) {
  std::array<core::Dual<T>, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = core::Dual<T>(x[i], v[i]);
  return out;
}
template <class T>
std::vector<core::Dual<T>> along(const std::vector<T>& x, const std::vector<T>& v) {
  std::vector<core::Dual<T>> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = core::Dual<T>(x[i], v[i]);
  return out;
}
template <class C>
auto constant(const C& x) {
  C zero = x;
  for (auto& z : zero) z = 0.0;
  return along(x, zero);
}

// L_v L_f h at (x, p): z = x + e1 v(x) (a Dual), then w = z + e2 f(z) (a Dual of Duals); h(w)'s
// e2-derivative is L_f h(z), its e1-derivative of that the directional derivative along v.
template <class D, class X, class Q>
auto lie_v_lie_f_h(const D& dynamics, const X& x, const Q& p, const X& v) {
  const auto z = along(x, v);
  const auto p1 = constant(p);
  const auto w = along(z, dynamics.f(z, p1));
  return dynamics.h(w, constant(p1)).d.d;
}

}  // namespace detail

template <class D, class X, class Q>
auto relative_degree_form(const D& dynamics, const X& x, const Q& p) {
  const auto fx = dynamics.f(x, p), gx = dynamics.g(x, p);
  const auto p1 = detail::constant(p);
  RelativeDegreeForm<typename X::value_type> r;
  r.y = dynamics.h(x, p);
  r.ydot = dynamics.h(detail::along(x, fx), p1).d;
  r.Lg_h = dynamics.h(detail::along(x, gx), p1).d;
  r.psi = detail::lie_v_lie_f_h(dynamics, x, p, fx);
  r.gamma = detail::lie_v_lie_f_h(dynamics, x, p, gx);
  return r;
}

template <InputAffinePlant P, class T>
RelativeDegreeForm<T> relative_degree_form(const std::array<T, P::kStates>& x, const std::array<T, P::kParameters>& p) {
  return relative_degree_form(StaticPlant<P>{}, x, p);
}

}  // namespace smcv::plants
