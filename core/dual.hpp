#pragma once
// Forward-mode automatic differentiation in one direction: Dual<T> = v + d eps, eps^2 = 0, on any
// scalar T a plant is evaluated on (double, the certified Interval, or a Dual itself, so that
// Dual<Dual<T>> gives the second directional derivatives the Lie derivatives L_f^2 h and L_g L_f h of
// (2.68)-(2.75) need). On T = Interval every operation is the interval's own, so the derivative of an
// enclosure is an enclosure of the derivative over the box.
//
// Why not Eigen's AutoDiffScalar (packaged with Eigen): it needs Eigen's NumTraits and its math over
// the inner scalar, which the interval type does not provide, and its derivative is a vector where
// a Lie derivative needs one direction. tests/test_relative_degree.cpp checks this type against
// AutoDiffScalar on double.
//
// The math a plant's dynamics may use, for every scalar type: + - * / with doubles, and sin, cos,
// exp, log, sqrt, square called unqualified after `using namespace smcv::plant_math;` (double takes std::,
// Dual and the interval type are found by argument-dependent lookup).
#include <cmath>

#include "core/math.hpp"

namespace smcv::core {

template <class T>
struct Dual {
  T v{}, d{};
  Dual() = default;
  Dual(double c) : v(c), d(0.0) {}   // NOLINT: a constant, as a literal in the dynamics
  Dual(const T& value, const T& derivative) : v(value), d(derivative) {}

  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }

  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
  friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  friend Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.v * b.d + a.d * b.v}; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const T q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
  }
  friend Dual operator+(const Dual& a, double c) { return {a.v + c, a.d}; }
  friend Dual operator+(double c, const Dual& a) { return {c + a.v, a.d}; }
  friend Dual operator-(const Dual& a, double c) { return {a.v - c, a.d}; }
  friend Dual operator-(double c, const Dual& a) { return {c - a.v, -a.d}; }
  friend Dual operator*(const Dual& a, double c) { return {a.v * c, a.d * c}; }
  friend Dual operator*(double c, const Dual& a) { return {c * a.v, c * a.d}; }
  friend Dual operator/(const Dual& a, double c) { return {a.v / c, a.d / c}; }
  friend Dual operator/(double c, const Dual& a) {
    const T q = c / a.v;
    return {q, -(q / a.v) * a.d};
  }
};


template <class T>
Dual<T> sin(const Dual<T>& a) {
  using std::cos, std::sin;
  return {sin(a.v), cos(a.v) * a.d};
}
template <class T>
Dual<T> cos(const Dual<T>& a) {
  using std::cos, std::sin;
  return {cos(a.v), -(sin(a.v) * a.d)};
}
template <class T>
Dual<T> exp(const Dual<T>& a) {
  using std::exp;
  const T e = exp(a.v);
  return {e, e * a.d};
}
template <class T>
Dual<T> log(const Dual<T>& a) {
  using std::log;
  return {log(a.v), a.d / a.v};
}
template <class T>
Dual<T> sqrt(const Dual<T>& a) {
  using std::sqrt;
  const T r = sqrt(a.v);
  return {r, a.d / (2.0 * r)};
}
template <class T>
Dual<T> square(const Dual<T>& a) {
  return {square(a.v), 2.0 * (a.v * a.d)};
}

}  // namespace smcv::core

// `using namespace smcv::plant_math;` in a plant's dynamics: sin, cos, exp, log, sqrt and square for every
// scalar type (numerics/interval.hpp adds the interval type's).
namespace smcv::plant_math {
using std::cos, std::exp, std::log, std::sin, std::sqrt;
using core::square;
}  // namespace smcv::plant_math
