#pragma once
// The certified interval type as a scalar of the generic laws (core/math.hpp): IntervalJet<N> holds an
// enclosure of a value over a box and, for N > 0, an enclosure of its gradient in N variables
// (forward-mode differentiation in interval arithmetic). IntervalJet<0> is the natural interval
// extension of a law; IntervalJet<2> gives the gradient the mean-value form needs.
//
// A comparison is a Tri: whether it holds for some point of the box and whether it holds for every
// point. select() of an undecided mask joins both sides (values and gradients); any() is "for some
// point", so a branch that no point of the box takes is skipped. The gradient of a select, of sgn, sat,
// abs, max and min is a valid enclosure only where the function is Lipschitz on the box (continuous
// across the branches that the box takes): sgn's gradient is 0, which holds only where its sign is
// fixed. The caller checks that before it uses a gradient.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/math.hpp"
#include "numerics/interval.hpp"

namespace smcv::numerics {

// The outcome of a comparison over a box.
struct Tri {
  bool possibly = false;    // some point satisfies it
  bool certainly = false;   // every point does
};

template <int N>
struct IntervalJet {
  Interval v;
  std::array<Interval, N> d{};
  bool constant = false;   // d is 0: a product or quotient skips its terms

  IntervalJet() : v(0.0), constant(true) { d.fill(Interval(0.0)); }
  explicit IntervalJet(double c) : v(c), constant(true) { d.fill(Interval(0.0)); }
  IntervalJet(const Interval& value, const std::array<Interval, N>& gradient) : v(value), d(gradient) {}
  // The k-th of N independent variables over `x`.
  static IntervalJet variable(const Interval& x, int k) {
    IntervalJet j(x, {});
    j.d.fill(Interval(0.0));
    j.d[k] = Interval(1.0);
    return j;
  }
};

namespace jet_detail {

// The enclosure of the slope of a function that has slope `inside` on part of the box and 0 on the
// rest: `inside` where every point has it, 0 where none has, their hull otherwise.
inline Interval kink(bool all, bool none, const Interval& inside) {
  if (all) return inside;
  if (none) return Interval(0.0);
  return boost::numeric::hull(inside, Interval(0.0));
}

// f(x) with value `value` and derivative enclosure `slope` over x: the chain rule.
template <int N>
IntervalJet<N> chain(const Interval& value, const Interval& slope, const IntervalJet<N>& x) {
  IntervalJet<N> r(value, {});
  r.constant = x.constant;
  for (int k = 0; k < N; ++k) r.d[k] = x.constant ? Interval(0.0) : slope * x.d[k];
  return r;
}

template <int N>
IntervalJet<N> join(const IntervalJet<N>& a, const IntervalJet<N>& b) {
  IntervalJet<N> r(boost::numeric::hull(a.v, b.v), {});
  r.constant = a.constant && b.constant;
  for (int k = 0; k < N; ++k) r.d[k] = boost::numeric::hull(a.d[k], b.d[k]);
  return r;
}

}  // namespace jet_detail

template <int N>
IntervalJet<N> operator+(const IntervalJet<N>& a, const IntervalJet<N>& b) {
  IntervalJet<N> r(a.v + b.v, {});
  r.constant = a.constant && b.constant;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
IntervalJet<N> operator-(const IntervalJet<N>& a, const IntervalJet<N>& b) {
  IntervalJet<N> r(a.v - b.v, {});
  r.constant = a.constant && b.constant;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
IntervalJet<N> operator-(const IntervalJet<N>& a) {
  IntervalJet<N> r(-a.v, {});
  r.constant = a.constant;
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N>
IntervalJet<N> operator*(const IntervalJet<N>& a, const IntervalJet<N>& b) {
  IntervalJet<N> r(a.v * b.v, {});
  r.constant = a.constant && b.constant;
  for (int k = 0; k < N; ++k)
    r.d[k] = b.constant ? a.d[k] * b.v : a.constant ? a.v * b.d[k] : a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N>
IntervalJet<N> operator/(const IntervalJet<N>& a, const IntervalJet<N>& b) {
  const Interval q = a.v / b.v;
  IntervalJet<N> r(q, {});
  r.constant = a.constant && b.constant;
  for (int k = 0; k < N; ++k) r.d[k] = b.constant ? a.d[k] / b.v : (a.d[k] - q * b.d[k]) / b.v;
  return r;
}

template <int N>
Tri operator<(const IntervalJet<N>& a, const IntervalJet<N>& b) { return {a.v.lower() < b.v.upper(), a.v.upper() < b.v.lower()}; }
template <int N>
Tri operator<=(const IntervalJet<N>& a, const IntervalJet<N>& b) { return {a.v.lower() <= b.v.upper(), a.v.upper() <= b.v.lower()}; }
template <int N>
Tri operator>(const IntervalJet<N>& a, const IntervalJet<N>& b) { return b < a; }
template <int N>
Tri operator>=(const IntervalJet<N>& a, const IntervalJet<N>& b) { return b <= a; }

}  // namespace smcv::numerics

namespace smcv::core {

template <int N>
struct ScalarOps<numerics::IntervalJet<N>> {
  using J = numerics::IntervalJet<N>;
  using Interval = numerics::Interval;
  using Mask = numerics::Tri;
  static constexpr bool kSetValued = true;

  static J sgn(const J& a) {   // monotone, sgn(0) = 0; slope 0 (valid where the sign is fixed)
    auto f = [](double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); };
    return numerics::jet_detail::chain(Interval(f(a.v.lower()), f(a.v.upper())), Interval(0.0), a);
  }
  static J sat(const J& a) {   // (5.55), monotone
    const Interval v(std::clamp(a.v.lower(), -1.0, 1.0), std::clamp(a.v.upper(), -1.0, 1.0));
    const bool inside = a.v.lower() > -1 && a.v.upper() < 1, outside = a.v.lower() >= 1 || a.v.upper() <= -1;
    return numerics::jet_detail::chain(v, numerics::jet_detail::kink(inside, outside, Interval(1.0)), a);
  }
  static J abs(const J& a) {
    const Interval s = a.v.lower() >= 0 ? Interval(1.0) : a.v.upper() <= 0 ? Interval(-1.0) : Interval(-1.0, 1.0);
    return numerics::jet_detail::chain(boost::numeric::abs(a.v), s, a);
  }
  static J square(const J& a) { return numerics::jet_detail::chain(boost::numeric::square(a.v), Interval(2.0) * a.v, a); }
  // a^p for a >= 0 and a constant p: the laws raise only |.| or a max with a positive floor.
  static J pow(const J& a, const J& p) {
    const double q = p.v.lower();
    return numerics::jet_detail::chain(numerics::pow_nonneg(a.v, q),
                                           N == 0 ? Interval(0.0) : Interval(q) * numerics::pow_nonneg(a.v, q - 1.0), a);
  }
  // |a|^p sgn(a), p > 0, monotone; its slope p |a|^(p-1) only on boxes that exclude 0.
  static J signed_pow(const J& a, double p) {
    return numerics::jet_detail::chain(
        numerics::signed_pow(a.v, p),
        N == 0 ? Interval(0.0) : Interval(p) * numerics::pow_nonneg(boost::numeric::abs(a.v), p - 1.0), a);
  }
  static J where_positive(const J& a) {
    J r = a;
    r.v = Interval(std::max(a.v.lower(), 0.0), std::max(a.v.upper(), 0.0));
    return r;
  }
  static J max(const J& a, const J& b) {
    if (a.v.lower() > b.v.upper()) return a;
    if (b.v.lower() > a.v.upper()) return b;
    J r = numerics::jet_detail::join(a, b);
    r.v = boost::numeric::max(a.v, b.v);
    return r;
  }
  static J min(const J& a, const J& b) {
    if (a.v.upper() < b.v.lower()) return a;
    if (b.v.upper() < a.v.lower()) return b;
    J r = numerics::jet_detail::join(a, b);
    r.v = boost::numeric::min(a.v, b.v);
    return r;
  }
  static J select(const Mask& m, const J& a, const J& b) {
    if (m.certainly) return a;
    if (!m.possibly) return b;
    return numerics::jet_detail::join(a, b);
  }
};

template <>
struct MaskOps<numerics::Tri> {
  static bool any(const numerics::Tri& m) { return m.possibly; }
};

}  // namespace smcv::core
