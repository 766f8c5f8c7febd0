#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "core/records.hpp"

using namespace smcv::core;

TEST(Core, SatIsSgnOutsideTheUnitBandAndIdentityInside) {   // (5.55)
  EXPECT_EQ(sat(2.5), 1.0);
  EXPECT_EQ(sat(-1.0), -1.0);
  EXPECT_EQ(sat(0.3), 0.3);
  EXPECT_EQ(sat(-2.5), -1.0);
  EXPECT_EQ(sat(-0.3), -0.3);
  EXPECT_EQ(sgn(0.0), 0.0);
  EXPECT_EQ(sgn(-3.0), -1.0);
}

TEST(Core, SignedPowIsOddAndMatchesPow) {
  EXPECT_DOUBLE_EQ(signed_pow(-8.0, 1.0 / 3.0), -2.0);
  EXPECT_DOUBLE_EQ(signed_pow(0.25, 0.5), 0.5);
  EXPECT_EQ(signed_pow(0.0, 0.8), 0.0);
}

TEST(Core, RngStreamsDependOnlyOnSeedAndIndex) {
  Rng a = make_rng(7, 3), b = make_rng(7, 3), c = make_rng(7, 4);
  const auto x = a();
  EXPECT_EQ(x, b());
  EXPECT_NE(x, c());
}

TEST(Core, InvalidParameterNamesFieldValueRuleAndEquation) {
  try {
    throw InvalidParameter("gamma", 1.5, "must lie in (0, 1)", "(5.39)");
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "gamma = 1.5. Violated rule: must lie in (0, 1) ((5.39))");
  }
  EXPECT_THROW(require_finite("beta", std::nan(""), "(5.39)"), InvalidParameter);
  EXPECT_THROW(require_all({{"h", "(1)", false, "x"}}), InvalidParameter);
}
