// IntervalJet, the certified interval type as a scalar of the generic laws: over random boxes, every
// operation's value encloses the double operation at points of the box, and where the function is
// Lipschitz on the box its gradient encloses every difference quotient (the mean-value theorem).
// Algorithm 3 itself (constrained_law) is checked the same way, with a broken gradient that must fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"
#include "core/random.hpp"
#include "numerics/interval_jet.hpp"

using namespace smcv;
using numerics::Interval;
using J0 = numerics::IntervalJet<0>;
using J1 = numerics::IntervalJet<1>;
using J2 = numerics::IntervalJet<2>;

namespace {

constexpr unsigned long long kSeed = 20261223;

bool in(double v, const Interval& x) { return v >= x.lower() && v <= x.upper(); }

// A function of one variable on double and on jets; `lipschitz(lo, hi)` says where its slope enclosure
// is claimed.
struct Op {
  const char* name;
  std::function<double(double)> f;
  std::function<J1(const J1&)> jet;
  std::function<bool(double, double)> lipschitz;
};

std::vector<Op> ops() {
  auto everywhere = [](double, double) { return true; };
  auto away_from_zero = [](double lo, double hi) { return lo > 0 || hi < 0; };
  return {
      {"sat", [](double x) { return core::sat(x); }, [](const J1& x) { return core::sat(x); }, everywhere},
      {"sgn", [](double x) { return core::sgn(x); }, [](const J1& x) { return core::sgn(x); }, away_from_zero},
      {"abs", [](double x) { return core::abs(x); }, [](const J1& x) { return core::abs(x); }, everywhere},
      {"square", [](double x) { return core::square(x); }, [](const J1& x) { return core::square(x); }, everywhere},
      {"signed_pow 0.6", [](double x) { return core::signed_pow(x, 0.6); }, [](const J1& x) { return core::signed_pow(x, 0.6); },
       away_from_zero},
      {"pow(max(|x|, 0.05), -0.4)", [](double x) { return std::pow(std::max(std::abs(x), 0.05), -0.4); },
       [](const J1& x) { return core::pow(core::max(core::abs(x), J1(0.05)), J1(-0.4)); }, everywhere},
      {"min(x, 0.3)", [](double x) { return core::min(x, 0.3); }, [](const J1& x) { return core::min(x, J1(0.3)); }, everywhere},
      {"select(x > 0.1, 2x, x / 3)", [](double x) { return x > 0.1 ? 2 * x : x / 3; },
       [](const J1& x) { return core::select(x > J1(0.1), J1(2.0) * x, x / J1(3.0)); },
       [](double lo, double hi) { return lo > 0.1 || hi <= 0.1; }},
      {"x (1 - x) / (1 + x^2)", [](double x) { return x * (1 - x) / (1 + x * x); },
       [](const J1& x) { return x * (J1(1.0) - x) / (J1(1.0) + core::square(x)); }, everywhere},
  };
}

}  // namespace

TEST(IntervalJet, EveryOperationEnclosesItsPointsAndItsDifferenceQuotients) {
  std::printf("seed %llu\n", kSeed);
  core::Rng rng = core::make_rng(kSeed, 1);
  for (const Op& op : ops()) {
    int value_escapes = 0, slope_escapes = 0, slope_checked = 0;
    for (int b = 0; b < 2000; ++b) {
      const double lo = core::uniform(rng, -2.0, 2.0), hi = lo + core::uniform(rng, 1e-6, 0.5);
      const J1 y = op.jet(J1::variable(Interval(lo, hi), 0));
      const bool lipschitz = op.lipschitz(lo, hi);
      for (int k = 0; k < 20; ++k) {
        const double a = core::uniform(rng, lo, hi), c = core::uniform(rng, lo, hi);
        if (!in(op.f(a), y.v)) ++value_escapes;
        if (lipschitz && std::abs(c - a) > 0.1 * (hi - lo)) {   // the quotient's rounding, from its operands
          ++slope_checked;
          const double tol = 4e-16 * (std::abs(op.f(a)) + std::abs(op.f(c)) + 1.0) / std::abs(c - a);
          if (!in((op.f(c) - op.f(a)) / (c - a), y.d[0] + Interval(-tol, tol))) ++slope_escapes;
        }
      }
    }
    EXPECT_EQ(value_escapes, 0) << op.name;
    EXPECT_EQ(slope_escapes, 0) << op.name << " of " << slope_checked;
    EXPECT_GT(slope_checked, 1000) << op.name;
  }
}

TEST(IntervalJet, ComparisonsAreUndecidedOnlyWhereTheBoxStraddles) {
  const J0 x(Interval(-1.0, 2.0), {}), pos(Interval(3.0, 4.0), {});
  EXPECT_TRUE((x < pos).certainly);
  EXPECT_FALSE((x > J0(0.0)).certainly);
  EXPECT_TRUE((x > J0(0.0)).possibly);
  EXPECT_FALSE((pos < J0(3.0)).possibly);
  // An undecided select joins both sides; a decided one keeps its side only.
  const J0 joined = core::select(x > J0(0.0), J0(5.0), J0(-5.0));
  EXPECT_EQ(joined.v.lower(), -5.0);
  EXPECT_EQ(joined.v.upper(), 5.0);
  EXPECT_EQ(core::select(pos > J0(0.0), J0(5.0), J0(-5.0)).v.lower(), 5.0);
  // where_positive: the positive part of the value, the gradient of its argument.
  const J1 w = core::where_positive(J1::variable(Interval(-1.0, 2.0), 0));
  EXPECT_EQ(w.v.lower(), 0.0);
  EXPECT_EQ(w.d[0].lower(), 1.0);
}

namespace {

const controllers::CsmcParams& params() {
  static const controllers::CsmcParams p = [] {
    controllers::CsmcParams q;
    q.Psi_M = 2.0, q.Gamma_m = 0.5, q.Gamma_M = 2.0, q.eta_m = 0.2, q.eta_dot_M = 0.3;
    q.mu_r = 0.5, q.mu_c = {0.5, 0.5}, q.mu_alpha = 1.0, q.beta = 1.0, q.gamma = 0.6, q.er_floor = 1e-4;   // not Table 5.3
    q.eps_r = 0.05, q.eps_c = {0.05, 0.05};
    return q;
  }();
  return p;
}
const controllers::QuadraticBound kBound{0.6, 0.3, 0.8};

// u of Algorithm 3 at a point and on a box, eta_ci = l - eps_ci (5.165).
double u_at(double er, double y) {
  const auto& p = params();
  const double l = kBound.value(er), l_dot = kBound.rate(er, y);
  return controllers::constrained_law(p, controllers::alpha(p), false, er, y, {l - p.eps_c[0], l - p.eps_c[1]}, {l_dot, l_dot}).u;
}
J2 u_on(const Interval& er, const Interval& y) {
  const auto& p = params();
  const J2 e = J2::variable(er, 0), v = J2::variable(y, 1);
  const J2 l = kBound.value(e), l_dot = kBound.rate(e, v);
  return controllers::constrained_law(p, controllers::alpha(p), false, e, v, {l - J2(p.eps_c[0]), l - J2(p.eps_c[1])}, {l_dot, l_dot}).u;
}

// Difference quotients of Algorithm 3 along er and y' at random points of random boxes away from
// er = 0 (where |er|^gamma has no bounded slope) that escape `scale` times the gradient's enclosure.
int quotient_escapes(double scale) {
  core::Rng rng = core::make_rng(kSeed, 2);
  int out = 0;
  for (int b = 0; b < 1000; ++b) {
    const double e = core::uniform(rng, 0.01, 0.8) * (b % 2 ? 1 : -1), we = core::uniform(rng, 1e-4, 5e-3);
    const double y = core::uniform(rng, -1.2, 1.2) * kBound.value(e), wy = core::uniform(rng, 1e-4, 5e-2);
    const J2 u = u_on(Interval(e, e + we), Interval(y, y + wy));
    for (int k = 0; k < 10; ++k) {
      const double a = core::uniform(rng, e, e + we), c = core::uniform(rng, e, e + we);
      const double v = core::uniform(rng, y, y + wy), w = core::uniform(rng, y, y + wy);
      const double ua = u_at(a, v), uc = u_at(c, v), uw = u_at(a, w);
      auto tol = [&](double x, double y, double h) { return 4e-15 * (std::abs(x) + std::abs(y) + 1.0) / h; };
      if (!in(ua, u.v)) ++out;
      if (std::abs(c - a) > 0.1 * we) {
        const double t = tol(ua, uc, std::abs(c - a));
        if (!in((uc - ua) / (c - a), Interval(scale) * u.d[0] + Interval(-t, t))) ++out;
      }
      if (std::abs(w - v) > 0.1 * wy) {
        const double t = tol(ua, uw, std::abs(w - v));
        if (!in((uw - ua) / (w - v), Interval(scale) * u.d[1] + Interval(-t, t))) ++out;
      }
    }
  }
  return out;
}

}  // namespace

TEST(IntervalJet, Algorithm3sGradientEnclosesItsDifferenceQuotients) {
  EXPECT_EQ(quotient_escapes(1.0), 0);
  // Broken: half the gradient's enclosure must miss some quotients.
  const int broken = quotient_escapes(0.5);
  std::printf("half the gradient misses %d difference quotients\n", broken);
  EXPECT_GT(broken, 0);
}
