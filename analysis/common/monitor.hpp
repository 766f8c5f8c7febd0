#pragma once
// The property monitor shared by the simulations: the worst margin of one property over a run
// (margin = bound - value, >= 0 holds), its discretization tolerance, and the verdict it gives.
#include <algorithm>
#include <limits>
#include <string>

#include "core/records.hpp"

namespace smcv::analysis {

struct Worst {
  double margin = std::numeric_limits<double>::infinity();
  double time = 0;
  double tolerance = 0;      // one tolerance for the run, or the one at the worst margin
  bool seen = false;
  bool per_step = false;     // tolerances given with each value
  double slack = std::numeric_limits<double>::infinity();   // min of margin + its tolerance
  void update(double m, double t) {
    seen = true;
    if (m < margin) margin = m, time = t;
  }
  // With the tolerance of this step (what this sampling interval can change).
  void update(double m, double t, double tol) {
    seen = per_step = true;
    if (m < margin) margin = m, time = t, tolerance = tol;
    slack = std::min(slack, m + tol);
  }
  bool holds() const { return per_step ? slack >= 0 : margin >= -tolerance; }
};

// Not reached: not applicable. Assumptions violated: the run says so (the margin still shows
// what happened) instead of passing or failing. Otherwise holds / violated against the tolerance.
inline core::Verdict verdict(const char* name, const Worst& w, bool assumptions_hold,
                             const std::string& assumption_detail) {
  core::Verdict v{name, core::Outcome::kNotApplicable, w.margin, w.tolerance, w.time, ""};
  if (!w.seen) {
    v.margin = 0;
    v.detail = "not reached in the simulated horizon";
  } else if (!assumptions_hold) {
    v.outcome = core::Outcome::kAssumptionViolated;
    v.detail = assumption_detail;
  } else {
    v.outcome = w.holds() ? core::Outcome::kHolds : core::Outcome::kViolated;
  }
  return v;
}

}  // namespace smcv::analysis
