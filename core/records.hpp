#pragma once
// Records shared by calculators, simulations and reports.
#include <string>
#include <vector>

namespace smcv::core {

// One assumption of a theorem: its id, the equation it comes from, whether it holds, and the
// numbers behind the decision.
struct Hypothesis {
  std::string id;
  std::string equation;
  bool holds = false;
  std::string detail;
};

// Throws InvalidParameter naming the first hypothesis that fails.
void require_all(const std::vector<Hypothesis>& hypotheses);
bool all_hold(const std::vector<Hypothesis>& hypotheses);

// A bound: the double value plus a rigorous enclosure [lo, hi] (Boost.Interval).
struct Certified {
  double value = 0;
  double lo = 0;
  double hi = 0;
  bool contains(double x) const { return lo <= x && x <= hi; }
};

// Outcome of a property check on a trace. `margin` >= 0 means the property held with that much
// room (bound minus worst value); `tolerance` is the discretization allowance derived from dt.
enum class Outcome { kHolds, kViolated, kAssumptionViolated, kNotApplicable };

struct Verdict {
  std::string property;
  Outcome outcome = Outcome::kNotApplicable;
  double margin = 0;
  double tolerance = 0;
  double time_of_worst = 0;
  std::string detail;
};

const char* to_string(Outcome outcome);

}  // namespace smcv::core
