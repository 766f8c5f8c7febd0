#pragma once
// The claims one report section states, built by its study from its own results (the `claims` array of
// the section's JSON): its campaigns' claims, Chapter 2's checks, theorem checks, reachability proofs,
// falsification searches, Theorem 6's excursions. The report's overview and its JUnit file are rendered
// from this list alone; the report never looks for claims elsewhere in a section.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/junit.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

struct SectionClaim {
  core::Claim claim;
  std::string checked_by;          // "32 of 32 runs, campaign seed 7", "40 of 40 steps, 1200 boxes"
  std::string measured;            // what was measured where no margin says it ("" : the claim's margin)
  bool negative_control = false;   // a deliberately broken variant's claim: it passes when the claim fails

  // A negative control passes when its claim was caught (exceeded, or its assumptions violated as the
  // variant must make them); any other claim when it holds (within tolerance).
  bool passes() const;
  // Neither passed nor failed: not checked or not certified (never a pass).
  bool skipped() const;
};

// A campaign's claims (the summary its study wrote: claims.hpp's JSON) and "assumptions hold in every
// run". With `certified` false, a claim that held is not certified (its bound rests on a supremum the
// interval arithmetic could not certify: `reason`).
std::vector<SectionClaim> campaign_section_claims(const nlohmann::json& summary, bool certified = true,
                                                  const std::string& reason = "");
// A negative control's campaign as one claim, "its campaign fails its claims": caught when a claim
// was exceeded or the runs' assumptions failed.
SectionClaim negative_campaign_claim(const nlohmann::json& summary);
// Chapter 2's checks (method_check.hpp's JSON array), one claim each.
std::vector<SectionClaim> checks_section_claims(const nlohmann::json& checks, unsigned long long seed);
// A claim one computation decides (a theorem check, a proof, a search, a count over excursions).
SectionClaim decided_claim(const std::string& statement, const std::string& equation, core::ClaimOutcome outcome,
                           const std::string& measured, const std::string& checked_by, const std::string& reason = "");

nlohmann::json section_claims_json(const std::vector<SectionClaim>& claims);
// Inverse of section_claims_json (a section read back by the report); throws nlohmann's errors.
std::vector<SectionClaim> section_claims_from_json(const nlohmann::json& claims);

// The exit code the claims give (README's table): 2 when one was not checked, not certified or had its
// assumptions violated, 1 when one was exceeded (or a negative control was not caught), else 0; says
// which on stderr, naming `section`.
int claims_exit_code(const std::string& section, const std::vector<SectionClaim>& claims);

// One JUnit case per claim: failed when it did not pass, skipped (with the reason) when not checked.
JunitSuite junit_of_claims(const std::string& name, const std::vector<SectionClaim>& claims);

}  // namespace smcv::analysis
