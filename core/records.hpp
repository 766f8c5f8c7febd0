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
  std::string remedy = {};   // what would satisfy it, in the scenario's keys (set by the study that knows them)
};

// Throws InvalidParameter naming the first hypothesis that fails.
void require_all(const std::vector<Hypothesis>& hypotheses);
bool all_hold(const std::vector<Hypothesis>& hypotheses);
// "`what` = v, must be finite and > 0": the hypothesis most parameter checks start with.
Hypothesis positive(const char* id, const char* equation, double v, const char* what);

// A bound: the double value plus a rigorous enclosure [lo, hi] (Boost.Interval).
struct Certified {
  double value = 0;
  double lo = 0;
  double hi = 0;
  bool contains(double x) const { return lo <= x && x <= hi; }
};

// Outcome of a property check on a trace. `margin` >= 0 means the property held with that much
// room (bound minus worst value): it holds; a margin in [-tolerance, 0) holds within the
// discretization tolerance, derived from dt and the bounds before the run; below that it is violated.
enum class Outcome { kHolds, kHoldsWithinTolerance, kViolated, kAssumptionViolated, kNotApplicable };

struct Verdict {
  std::string property;
  Outcome outcome = Outcome::kNotApplicable;
  double margin = 0;
  double tolerance = 0;
  double time_of_worst = 0;
  std::string detail;
  std::string unit;              // of margin and tolerance
  std::string tolerance_rule;    // the formula the tolerance comes from
  double tolerance_bound = 0;    // the smallest value of the bound the tolerance is compared with
  bool meaningful = true;        // tolerance <= kMeaningfulFraction tolerance_bound (monitor.hpp)
  double worst_ratio = 0;        // largest value / bound seen (the bound's tightness); NaN: none
};

const char* to_string(Outcome outcome);

// What a campaign establishes about one claim, over all its runs. Not checked (no run reached it)
// and assumption violated (every run that reached it had its assumptions fail) are never a pass.
enum class ClaimOutcome { kHolds, kHoldsWithinTolerance, kExceeded, kNotChecked, kAssumptionViolated, kNotCertified };

// One claim, typed: every rendering (text, summary JSON, JUnit, the report's overview, the exit code)
// is made from these fields.
struct Claim {
  std::string id;                  // the property as the runs name it: statement and equation
  std::string statement;           // "|er| <= er_M after tf"
  std::string equation;            // "(5.118)"
  std::string unit;                // of the bound, the margin and the tolerance
  double bound = 0;                // the smallest value of the bound the runs compared with
  double worst_ratio = 0;          // largest value / bound seen; NaN: no positive bound
  double worst_margin = 0;         // smallest bound - value over the checking runs
  double tolerance = 0;            // the discretization tolerance at that margin
  int worst_run = -1;              // the run of the worst margin (-1: none)
  int runs_checked = 0;            // runs whose assumptions held and that reached it
  int runs_unreached = 0;          // runs whose horizon ended before it applied
  int runs_assumption_failed = 0;  // runs that reached it with their assumptions violated
  ClaimOutcome outcome = ClaimOutcome::kNotChecked;
  std::string reason;              // why it is not checked (or not certified), and what would fix it
  bool passes() const { return outcome == ClaimOutcome::kHolds || outcome == ClaimOutcome::kHoldsWithinTolerance; }
};

const char* to_string(ClaimOutcome outcome);

}  // namespace smcv::core
