#pragma once
// Boost.Interval with a rounding policy that needs no rounding-mode changes (OutwardRounding below),
// and outward-widened elementary functions: glibc's pow/sin/cos are accurate to < 1 ulp, so widening
// each end by 4 ulps gives rigorous enclosures.
#include <bit>
#include <boost/numeric/interval.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

namespace smcv::numerics {

namespace bi = boost::numeric::interval_lib;

// The neighbouring doubles, as std::nextafter toward -inf / +inf (same results, tested), without the
// library call: every inexact operation of an enclosure takes one.
inline double next_down(double x) {
  if (std::isnan(x) || x == -std::numeric_limits<double>::infinity()) return x;
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits - 1 : bits + 1);
}
inline double next_up(double x) { return -next_down(-x); }

inline double down(double x, int ulps = 4) {
  for (int i = 0; i < ulps; ++i) x = next_down(x);
  return x;
}
inline double up(double x, int ulps = 4) {
  for (int i = 0; i < ulps; ++i) x = next_up(x);
  return x;
}

// The rounding policy of every enclosure: directed rounding without changing the FPU rounding mode.
// Boost's own policies (rounded_arith_std) switch the mode with fesetround, and GCC moves and merges
// floating-point operations across that call even with -frounding-math (GCC bug 34678): at -O3 the
// lower end of [1] / [3] came out as the upper one (tests/test_interval.cpp). Here each operation is
// computed to nearest and its exact error is recovered by an error-free transformation (TwoSum for
// + and -, fma for *, / and sqrt); the result moves one ulp outward only when it was inexact in that
// direction. Near underflow, where those transformations lose exactness, both ends move one ulp.
// Elementary functions: glibc's exp, log, pow, sin, cos, ... are accurate to < 1 ulp; each end moves
// 4 ulps outward.
struct OutwardRounding {
  using unprotected_rounding = OutwardRounding;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kTiny = 0x1p-960;   // below this, widen unconditionally

  static double pred(double x) { return down(x, 1); }
  static double succ(double x) { return up(x, 1); }
  // `r` rounds the exact value v; `error_sign` is the sign of v - r (0: exact).
  static double lower(double r, double error_sign) {
    if (std::isnan(r) || r == -kInf) return r;
    if (std::abs(r) < kTiny || !std::isfinite(error_sign) || r == kInf) return pred(r);
    return error_sign < 0 ? pred(r) : r;
  }
  static double upper(double r, double error_sign) {
    if (std::isnan(r) || r == kInf) return r;
    if (std::abs(r) < kTiny || !std::isfinite(error_sign) || r == -kInf) return succ(r);
    return error_sign > 0 ? succ(r) : r;
  }
  static double sum_error(double x, double y, double s) {   // TwoSum: x + y - s exactly
    const double yy = s - x;
    return (x - (s - yy)) + (y - yy);
  }
  static double quotient_error(double x, double y, double q) {   // sign of x / y - q
    const double r = std::fma(-q, y, x);                         // x - q y exactly
    return y > 0 ? r : -r;
  }

  void init() {}
  template <class U> double conv_down(const U& v) { const double d = static_cast<double>(v); return static_cast<U>(d) == v ? d : pred(d); }
  template <class U> double conv_up(const U& v) { const double d = static_cast<double>(v); return static_cast<U>(d) == v ? d : succ(d); }
  double add_down(double x, double y) { const double s = x + y; return lower(s, sum_error(x, y, s)); }
  double add_up(double x, double y) { const double s = x + y; return upper(s, sum_error(x, y, s)); }
  double sub_down(double x, double y) { return add_down(x, -y); }
  double sub_up(double x, double y) { return add_up(x, -y); }
  double mul_down(double x, double y) { const double p = x * y; return lower(p, std::fma(x, y, -p)); }
  double mul_up(double x, double y) { const double p = x * y; return upper(p, std::fma(x, y, -p)); }
  double div_down(double x, double y) { const double q = x / y; return lower(q, quotient_error(x, y, q)); }
  double div_up(double x, double y) { const double q = x / y; return upper(q, quotient_error(x, y, q)); }
  double median(double x, double y) { return 0.5 * x + 0.5 * y; }
  double sqrt_down(double x) { const double r = std::sqrt(x); return lower(r, std::fma(-r, r, x)); }
  double sqrt_up(double x) { const double r = std::sqrt(x); return upper(r, std::fma(-r, r, x)); }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }

#define SMCV_OUTWARD_FUNCTION(f)                                    \
  double f##_down(double x) { return down(std::f(x)); }             \
  double f##_up(double x) { return up(std::f(x)); }
  SMCV_OUTWARD_FUNCTION(exp)
  SMCV_OUTWARD_FUNCTION(log)
  SMCV_OUTWARD_FUNCTION(sin)
  SMCV_OUTWARD_FUNCTION(cos)
  SMCV_OUTWARD_FUNCTION(tan)
  SMCV_OUTWARD_FUNCTION(asin)
  SMCV_OUTWARD_FUNCTION(acos)
  SMCV_OUTWARD_FUNCTION(atan)
  SMCV_OUTWARD_FUNCTION(sinh)
  SMCV_OUTWARD_FUNCTION(cosh)
  SMCV_OUTWARD_FUNCTION(tanh)
  SMCV_OUTWARD_FUNCTION(asinh)
  SMCV_OUTWARD_FUNCTION(acosh)
  SMCV_OUTWARD_FUNCTION(atanh)
#undef SMCV_OUTWARD_FUNCTION
};

using Interval = boost::numeric::interval<double, bi::policies<OutwardRounding, bi::checking_base<double>>>;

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

// The elementary functions a plant's dynamics call unqualified (core/dual.hpp's plant_math), found by
// argument-dependent lookup (OutwardRounding, the interval type's policy, is declared here) before
// boost::numeric's templates: each end moved outward.
inline Interval sin(const Interval& x) { return sin_enc(x); }
inline Interval cos(const Interval& x) { return cos_enc(x); }
inline Interval exp(const Interval& x) { return widen(boost::numeric::exp(x)); }
inline Interval log(const Interval& x) { return widen(boost::numeric::log(x)); }
inline Interval sqrt(const Interval& x) { return boost::numeric::sqrt(x); }
inline Interval square(const Interval& x) { return boost::numeric::square(x); }

}  // namespace smcv::numerics
