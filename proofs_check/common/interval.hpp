#pragma once
// Boost.Interval with outward-widened transcendental functions. The `rounded_transc_std` policy
// trusts libm; glibc's pow/sin/cos are accurate to < 1 ulp, so widening each end by 4 ulps gives
// rigorous enclosures (DESIGN.md, "Theorem calculators").
#include <boost/numeric/interval.hpp>
#include <cmath>
#include <limits>

#include "core/records.hpp"

namespace smcv::proofs_check {

namespace bi = boost::numeric::interval_lib;
using Interval = boost::numeric::interval<
    double, bi::policies<bi::save_state<bi::rounded_transc_std<double>>, bi::checking_base<double>>>;

inline double down(double x, int ulps = 4) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}
inline double up(double x, int ulps = 4) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, std::numeric_limits<double>::infinity());
  return x;
}
inline Interval widen(const Interval& x) { return Interval(down(x.lower()), up(x.upper())); }

// x^p for x >= 0 (monotone in x for fixed p).
inline Interval pow_nonneg(const Interval& x, double p) {
  const double a = std::pow(std::max(x.lower(), 0.0), p);
  const double b = std::pow(x.upper(), p);
  return p >= 0 ? Interval(down(a), up(b)) : Interval(down(b), up(a));
}

// |x|^p sgn(x), p > 0: monotone increasing in x.
inline Interval signed_pow(const Interval& x, double p) {
  auto f = [p](double v) { return v >= 0 ? std::pow(v, p) : -std::pow(-v, p); };
  return Interval(down(f(x.lower())), up(f(x.upper())));
}

inline Interval cos_enc(const Interval& x) {
  const Interval c = widen(boost::numeric::cos(x));
  return Interval(std::max(c.lower(), -1.0), std::min(c.upper(), 1.0));
}
inline Interval sin_enc(const Interval& x) {
  const Interval s = widen(boost::numeric::sin(x));
  return Interval(std::max(s.lower(), -1.0), std::min(s.upper(), 1.0));
}

inline Interval sqrt2_enc() { return boost::numeric::sqrt(Interval(2.0)); }

// A double value with its enclosure, the enclosure widened to contain the value.
inline core::Certified certified(double value, const Interval& enc) {
  return {value, std::min(enc.lower(), value), std::max(enc.upper(), value)};
}

}  // namespace smcv::proofs_check
