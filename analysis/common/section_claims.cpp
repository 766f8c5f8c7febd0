#include "analysis/common/section_claims.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/method_check.hpp"

namespace smcv::analysis {

using core::ClaimOutcome;
using nlohmann::json;

bool SectionClaim::passes() const {
  if (negative_control) return claim.outcome == ClaimOutcome::kExceeded || claim.outcome == ClaimOutcome::kAssumptionViolated;
  return claim.passes();
}

bool SectionClaim::skipped() const {
  return !negative_control && (claim.outcome == ClaimOutcome::kNotChecked || claim.outcome == ClaimOutcome::kNotCertified);
}

std::vector<SectionClaim> campaign_section_claims(const json& summary, bool certified, const std::string& reason) {
  const auto seed = summary.value("seed", 0ULL);
  const int runs = summary.at("runs").get<int>();
  std::vector<SectionClaim> out;
  for (core::Claim& c : claims_from_json(summary.at("claims"))) {
    if (!certified && c.passes()) c.outcome = ClaimOutcome::kNotCertified, c.reason = reason;
    const std::string checked_by = fmt::format("{} of {} runs, campaign seed {}", c.runs_checked, runs, seed);
    out.push_back({std::move(c), checked_by, ""});
  }
  const int bad = summary.at("assumption_violations").get<int>();
  out.push_back(decided_claim("assumptions hold in every run", "", bad > 0 ? ClaimOutcome::kAssumptionViolated : ClaimOutcome::kHolds,
                              fmt::format("{} of {} runs had their assumptions violated (they verify nothing)", bad, runs),
                              fmt::format("{} runs, campaign seed {}", runs, seed)));
  return out;
}

SectionClaim negative_campaign_claim(const json& summary) {
  bool caught = summary.at("assumption_violations").get<int>() > 0 || summary.at("bound_violations").get<int>() > 0;
  for (const auto& c : claims_from_json(summary.at("claims"))) caught |= c.outcome == ClaimOutcome::kExceeded;
  SectionClaim s = decided_claim("its campaign fails its claims", "", caught ? ClaimOutcome::kExceeded : ClaimOutcome::kHolds,
                                 fmt::format("{}: {} bound violations, {} assumption violations", caught ? "caught" : "NOT caught",
                                             summary.at("bound_violations").get<int>(), summary.at("assumption_violations").get<int>()),
                                 fmt::format("{} runs, campaign seed {}", summary.at("runs").get<int>(), summary.value("seed", 0ULL)));
  s.negative_control = true;
  return s;
}

std::vector<SectionClaim> checks_section_claims(const json& checks, unsigned long long seed) {
  std::vector<SectionClaim> out;
  for (const auto& j : checks) {
    const MethodCheck m = method_check_from_json(j);
    out.push_back({claim_of(m), fmt::format("{} runs, seed {}", m.runs, seed),
                   m.runs == 0 ? "no run checked it" : fmt::format("{} of {} runs exceeded the bound (per run: its section)", m.violations, m.runs)});
  }
  return out;
}

SectionClaim decided_claim(const std::string& statement, const std::string& equation, ClaimOutcome outcome,
                           const std::string& measured, const std::string& checked_by, const std::string& reason) {
  SectionClaim s;
  s.claim.statement = statement;
  s.claim.equation = equation;
  s.claim.id = equation.empty() ? statement : statement + " " + equation;
  s.claim.worst_ratio = std::nan("");
  s.claim.outcome = outcome;
  s.claim.reason = reason;
  s.measured = measured;
  s.checked_by = checked_by;
  return s;
}

json section_claims_json(const std::vector<SectionClaim>& claims) {
  std::vector<core::Claim> typed;
  for (const auto& c : claims) typed.push_back(c.claim);
  json out = claims_json(typed);
  for (std::size_t k = 0; k < claims.size(); ++k) {
    out[k]["checked_by"] = claims[k].checked_by;
    out[k]["measured"] = claims[k].measured;
    out[k]["negative_control"] = claims[k].negative_control;
    out[k]["passes"] = claims[k].passes();
  }
  return out;
}

std::vector<SectionClaim> section_claims_from_json(const json& claims) {
  std::vector<SectionClaim> out;
  const std::vector<core::Claim> typed = claims_from_json(claims);
  for (std::size_t k = 0; k < typed.size(); ++k)
    out.push_back({typed[k], claims[k].at("checked_by").get<std::string>(), claims[k].at("measured").get<std::string>(),
                   claims[k].at("negative_control").get<bool>()});
  return out;
}

int claims_exit_code(const std::string& section, const std::vector<SectionClaim>& claims) {
  int code = 0;
  for (const auto& s : claims) {
    if (s.passes()) continue;
    const bool usage = s.skipped() || (!s.negative_control && s.claim.outcome == ClaimOutcome::kAssumptionViolated);
    std::cerr << fmt::format("smcverify: {}: {}{}: {}{}\n", section, s.negative_control ? "negative control: " : "", s.claim.id,
                             s.negative_control ? "not caught" : core::to_string(s.claim.outcome),
                             s.claim.reason.empty() ? "" : " (" + s.claim.reason + ")");
    code = std::max(code, usage ? 2 : 1);
  }
  return code;
}

JunitSuite junit_of_claims(const std::string& name, const std::vector<SectionClaim>& claims) {
  JunitSuite suite{name, {}};
  for (const auto& s : claims) {
    const core::Claim& c = s.claim;
    const std::string what = !s.measured.empty() ? s.measured
                             : c.worst_run >= 0
                                 ? fmt::format("worst margin {:.6g} {} (tolerance {:.3g}) in run {}", c.worst_margin, c.unit, c.tolerance, c.worst_run)
                                 : "";
    std::string detail = what;
    if (!c.reason.empty() && c.reason != what) detail += (detail.empty() ? "" : "; ") + c.reason;
    const std::string message = fmt::format("{}{}{}; {}", core::to_string(c.outcome), detail.empty() ? "" : ": ", detail, s.checked_by);
    suite.cases.push_back({s.negative_control ? "negative control: " + c.id : c.id, name, !s.passes() && !s.skipped(), s.skipped(), message});
  }
  return suite;
}

}  // namespace smcv::analysis
