#include "core/records.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::core {

void require_all(const std::vector<Hypothesis>& hypotheses) {
  for (const auto& h : hypotheses)
    if (!h.holds)
      throw InvalidParameter(h.id + ": " + h.detail + " (" + h.equation + ")" +
                             (h.remedy.empty() ? std::string() : "; to satisfy it: " + h.remedy));
}

bool all_hold(const std::vector<Hypothesis>& hypotheses) {
  for (const auto& h : hypotheses)
    if (!h.holds) return false;
  return true;
}

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kHolds: return "holds";
    case Outcome::kHoldsWithinTolerance: return "holds within tolerance";
    case Outcome::kViolated: return "violated";
    case Outcome::kAssumptionViolated: return "assumption violated";
    case Outcome::kNotApplicable: return "not applicable";
  }
  return "unknown";
}

const char* to_string(ClaimOutcome outcome) {
  switch (outcome) {
    case ClaimOutcome::kHolds: return "holds";
    case ClaimOutcome::kHoldsWithinTolerance: return "holds within tolerance";
    case ClaimOutcome::kExceeded: return "exceeded";
    case ClaimOutcome::kNotChecked: return "not checked";
    case ClaimOutcome::kAssumptionViolated: return "assumption violated";
    case ClaimOutcome::kNotCertified: return "not certified";
  }
  return "unknown";
}

Hypothesis positive(const char* id, const char* equation, double v, const char* what) {
  return {id, equation, std::isfinite(v) && v > 0, fmt::format("{} = {}, must be finite and > 0", what, v)};
}

}  // namespace smcv::core
