// Rounding canary: in this Release build the suite's intervals really round
// outward, for operands known at compile time and for operands known only at run time. With Boost's
// mode-switching policy (rounded_arith_std) these tests failed at -O3, with and without
// -frounding-math: [1] / [3] came out as a point. Each enclosure is checked against the exact value with an
// error-free transformation (fma, TwoSum), not with the interval code itself.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "proofs_check/common/certified.hpp"

using smcv::numerics::Interval;

namespace {

// lo <= a / b <= hi exactly, for b > 0: the remainders a - lo b and a - hi b (exact through fma)
// have the right signs.
void expect_encloses_quotient(const Interval& q, double a, double b) {
  EXPECT_GE(std::fma(-q.lower(), b, a), 0.0) << q.lower();
  EXPECT_LE(std::fma(-q.upper(), b, a), 0.0) << q.upper();
}

// lo <= a + b <= hi exactly: s + e = a + b with s = fl(a + b) (TwoSum).
void expect_encloses_sum(const Interval& s, double a, double b) {
  const double sum = a + b, bb = sum - a, err = (a - (sum - bb)) + (b - bb);
  EXPECT_TRUE(s.lower() < sum || (s.lower() == sum && err >= 0)) << s.lower();
  EXPECT_TRUE(s.upper() > sum || (s.upper() == sum && err <= 0)) << s.upper();
}

}  // namespace

TEST(IntervalRounding, ConstantOperandsRoundOutward) {
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_LT(third.lower(), third.upper()) << "1/3 is not a double: its enclosure cannot be a point";
  expect_encloses_quotient(third, 1.0, 3.0);
  const Interval sum = Interval(0.1) + Interval(0.2);
  EXPECT_LT(sum.lower(), sum.upper());
  expect_encloses_sum(sum, 0.1, 0.2);
  const Interval r2 = smcv::numerics::sqrt2_enc();
  EXPECT_LT(std::fma(r2.lower(), r2.lower(), -2.0), 0.0);
  EXPECT_GT(std::fma(r2.upper(), r2.upper(), -2.0), 0.0);
}

TEST(IntervalRounding, ExactResultsStayPoints) {
  EXPECT_EQ((Interval(1.0) + Interval(2.0)).lower(), 3.0);
  EXPECT_EQ((Interval(1.0) + Interval(2.0)).upper(), 3.0);
  EXPECT_EQ((Interval(6.0) / Interval(3.0)).lower(), 2.0);
  EXPECT_EQ(sqrt(Interval(9.0)).upper(), 3.0);
}

TEST(IntervalRounding, RuntimeOperandsRoundOutward) {
  volatile double v_one = 1.0, v_seven = 7.0, v_a = 0.7, v_b = 0.11;   // unknown to the optimizer
  const double one = v_one, seven = v_seven, a = v_a, b = v_b;
  const Interval q = Interval(one) / Interval(seven);
  EXPECT_LT(q.lower(), q.upper());
  expect_encloses_quotient(q, one, seven);
  const Interval s = Interval(a) + Interval(b);
  EXPECT_LT(s.lower(), s.upper());
  expect_encloses_sum(s, a, b);
  const Interval m = Interval(a) * Interval(b);
  EXPECT_LT(m.lower(), m.upper());
  EXPECT_GE(std::fma(a, b, -m.lower()), 0.0);   // exact a b >= lo
  EXPECT_LE(std::fma(a, b, -m.upper()), 0.0);   // exact a b <= hi
}

// certified(): the enclosure is the interval formulation's, never widened to fit the double value; a
// value outside it (a formula that disagrees with its interval twin) is an internal error.
TEST(IntervalRounding, ACertifiedValueOutsideItsEnclosureIsAnError) {
  const auto c = smcv::proofs_check::certified("x (1.1)", 2.5, Interval(2.0, 3.0));
  EXPECT_EQ(c.lo, 2.0);
  EXPECT_EQ(c.hi, 3.0);
  try {
    smcv::proofs_check::certified("tau1 (5.122)", 1.0, Interval(2.0, 3.0));
    ADD_FAILURE() << "a value below its enclosure";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("tau1 (5.122): the value 1 lies outside"), std::string::npos) << e.what();
  }
  EXPECT_THROW(smcv::proofs_check::certified("x (1.1)", 3.5, Interval(2.0, 3.0)), std::logic_error);
  EXPECT_THROW(smcv::proofs_check::certified("x (1.1)", std::nan(""), Interval(2.0, 3.0)), std::logic_error);
}

// next_down / next_up are std::nextafter toward -inf / +inf at every kind of double: zeros, subnormals,
// the smallest normals, powers of two (where the spacing changes), the largest finite values, infinities.
TEST(IntervalRounding, NeighboursAreNextafters) {
  using smcv::numerics::next_down;
  using smcv::numerics::next_up;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs{0.0, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::max(), inf, 1.0, 0.5, 2.0, 1e-310, 0.1, 3.0, 1e300};
  for (std::size_t i = 0, n = xs.size(); i < n; ++i) xs.push_back(-xs[i]);
  for (double x : xs) {
    EXPECT_EQ(next_down(x), std::nextafter(x, -inf)) << x;
    EXPECT_EQ(next_up(x), std::nextafter(x, inf)) << x;
  }
  EXPECT_TRUE(std::isnan(next_up(std::nan(""))));
  // Below a power of two the spacing is half the spacing above it.
  EXPECT_EQ(1.0 - next_down(1.0), 0.5 * (next_up(1.0) - 1.0));
}
