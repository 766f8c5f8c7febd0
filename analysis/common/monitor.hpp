#pragma once
// The property monitor shared by the simulations: the worst margin of one property over a run
// (margin = bound - value, >= 0 holds), its discretization tolerance, and the verdict it gives.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/records.hpp"

namespace smcv::analysis {

// A tolerance above this fraction of the bound it is compared with makes the check not meaningful at
// this dt (a value up to twice the bound would pass): the commands refuse to run it unless
// --accept-coarse-dt is given.
inline constexpr double kMeaningfulFraction = 1.0;

// The discretization tolerance of one property: what one sampling interval can change in it, from
// dt and the bounds before the run (never from the run), the rule it comes from, and the smallest
// value of the bound it is compared with.
struct Tolerance {
  double value = 0;
  double bound = 0;
  const char* rule = "";
  bool meaningful() const { return value <= kMeaningfulFraction * bound; }
};

// One line naming a tolerance that is not meaningful: what, the tolerance with its rule, the bound.
inline std::string coarse_line(const std::string& what, const char* unit, const Tolerance& t) {
  return fmt::format("{}: tolerance {:.4g} {} ({}) exceeds {} x the bound {:.4g} {}", what, t.value, unit, t.rule,
                     kMeaningfulFraction, t.bound, unit);
}

// The worst of one property over a run: its smallest margin (bound - value) with the time and the
// tolerance there, and its largest value / bound (how tight the bound is; NaN if no bound was positive).
struct Worst {
  double margin = std::numeric_limits<double>::infinity();
  double time = 0;
  Tolerance tolerance;       // the one at the worst margin
  bool seen = false;
  bool meaningful = true;    // every tolerance used was meaningful
  double slack = std::numeric_limits<double>::infinity();   // min of margin + its tolerance
  double ratio = std::numeric_limits<double>::quiet_NaN();  // max of value / bound over positive bounds
  void update(double bound, double value, double t, const Tolerance& tol) {
    const double m = bound - value;
    seen = true;
    if (m < margin) margin = m, time = t, tolerance = tol;
    slack = std::min(slack, m + tol.value);
    meaningful &= tol.meaningful();
    if (bound > 0 && !std::isnan(value) && (std::isnan(ratio) || value / bound > ratio)) ratio = value / bound;
  }
};

// Not reached: not applicable. Assumptions violated: the run says so (the margin still shows
// what happened) instead of passing or failing. Otherwise holds (margin >= 0), holds within the
// tolerance (margin + tolerance >= 0 at every step), or violated.
inline core::Verdict verdict(const char* name, const char* unit, const Worst& w, bool assumptions_hold,
                             const std::string& assumption_detail) {
  core::Verdict v{name, core::Outcome::kNotApplicable, w.margin, w.tolerance.value, w.time, "", unit,
                  w.tolerance.rule, w.tolerance.bound, w.meaningful, w.ratio};
  if (!w.seen) {
    v.margin = 0;
    v.detail = "not reached in the simulated horizon";
  } else if (!assumptions_hold) {
    v.outcome = core::Outcome::kAssumptionViolated;
    v.detail = assumption_detail;
  } else {
    v.outcome = w.margin >= 0   ? core::Outcome::kHolds
                : w.slack >= 0 ? core::Outcome::kHoldsWithinTolerance
                               : core::Outcome::kViolated;
  }
  return v;
}

}  // namespace smcv::analysis
