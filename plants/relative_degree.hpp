#pragma once
// The relative-degree-two form of a single-input plant (2.68)-(2.75), (5.33), by automatic
// differentiation (core/dual.hpp), for every scalar type the plant is written for:
//   y_r = h,  y_r' = L_f h,  L_g h (zero for relative degree two),
//   y_r'' = L_f^2 h + L_g L_f h u = Psi + Gamma u                                  (5.33)
// L_v phi(x) = d/de phi(x + e v(x)) at e = 0 is one directional derivative (a Dual); L_v L_f h is the
// directional derivative along v of L_f h, itself a Dual inside: Dual<Dual<T>>. On the interval type
// each is an enclosure over the box of states and parameters given.
#include <array>

#include "core/dual.hpp"
#include "plants/input_affine_plant.hpp"

namespace smcv::plants {

template <class T>
struct RelativeDegreeForm {
  T y{}, ydot{};      // h and L_f h (5.29)
  T Lg_h{};           // L_g h: zero where the relative degree is two
  T psi{}, gamma{};   // L_f^2 h and L_g L_f h (5.33)
};

namespace detail {

template <class T, std::size_t N>
std::array<core::Dual<T>, N> along(const std::array<T, N>& x, const std::array<T, N>& v) {
  std::array<core::Dual<T>, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = core::Dual<T>(x[i], v[i]);
  return out;
}

template <class T, std::size_t N>
std::array<core::Dual<T>, N> constant(const std::array<T, N>& x) {
  return along(x, std::array<T, N>{});
}

// L_v L_f h at (x, p): z = x + e1 v(x) (a Dual), then w = z + e2 f(z) (a Dual of Duals); h(w)'s
// e2-derivative is L_f h(z), its e1-derivative of that the directional derivative along v.
template <InputAffinePlant P, class T>
T lie_v_lie_f_h(const std::array<T, P::kStates>& x, const std::array<T, P::kParameters>& p,
                const std::array<T, P::kStates>& v) {
  const auto z = along(x, v);
  const auto p1 = constant(p);
  const auto w = along(z, P::f(z, p1));
  return P::h(w, constant(p1)).d.d;
}

}  // namespace detail

template <InputAffinePlant P, class T>
RelativeDegreeForm<T> relative_degree_form(const std::array<T, P::kStates>& x, const std::array<T, P::kParameters>& p) {
  const auto fx = P::f(x, p), gx = P::g(x, p);
  const auto p1 = detail::constant(p);
  RelativeDegreeForm<T> r;
  r.y = P::h(x, p);
  r.ydot = P::h(detail::along(x, fx), p1).d;
  r.Lg_h = P::h(detail::along(x, gx), p1).d;
  r.psi = detail::lie_v_lie_f_h<P>(x, p, fx);
  r.gamma = detail::lie_v_lie_f_h<P>(x, p, gx);
  return r;
}

}  // namespace smcv::plants
