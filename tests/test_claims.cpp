// Claims from campaign lines (analysis/common/claims.hpp) and the checks on a line read back
// (campaign_store.hpp): hand-built lines whose claims are known, a claim no run reached, the exit code.
// A report section's claims (section_claims.hpp): negative controls, not certified, falsification
// whose every run failed its assumptions, the JSON read back, the exit code and JUnit made from them.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>

#include "analysis/common/campaign_store.hpp"
#include "analysis/common/claims.hpp"
#include "analysis/common/command_output.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/method_check.hpp"
#include "analysis/common/robustness_search.hpp"
#include "analysis/common/section_claims.hpp"
#include "core/errors.hpp"

using namespace smcv;
using nlohmann::json;

namespace {

json verdict(const std::string& property, const std::string& outcome, double margin, double tol = 0.01,
             double bound = 1, json ratio = 0.5) {
  return {{"property", property}, {"outcome", outcome}, {"unit", "rad"}, {"margin", margin}, {"tolerance", tol},
          {"tolerance_bound", bound}, {"worst_ratio", ratio}};
}

json line(int index, bool assumptions, json verdicts) {
  bool violated = false;
  for (const auto& v : verdicts) violated |= v["outcome"] == "violated";
  return {{"index", index}, {"campaign", "c0"}, {"assumptions_hold", assumptions}, {"passed", assumptions && !violated},
          {"verdicts", std::move(verdicts)}};
}

}  // namespace

TEST(Claims, SplitEquation) {
  const auto [statement, equation] = analysis::split_equation("|er| <= er_M after tf (5.118)");
  EXPECT_EQ(statement, "|er| <= er_M after tf");
  EXPECT_EQ(equation, "(5.118)");
  EXPECT_EQ(analysis::split_equation("constraints (5.31)-(5.32)").second, "(5.31)-(5.32)");
  EXPECT_EQ(analysis::split_equation("speed (m/s)").second, "");   // no digit after "(": no equation
}

// Three runs, three claims: A checked by all (worst margin -0.005 in run 2: within tolerance), B exceeded
// in run 1, C reached by no run.
TEST(Claims, AggregatesRunsAndNeverPassesAClaimNoRunChecked) {
  std::map<int, json> lines;
  lines[0] = line(0, true, {verdict("A (1.1)", "holds", 0.2), verdict("B (1.2)", "holds", 0.1, 0.01, 2, 0.25),
                            verdict("C (1.3)", "not applicable", 0)});
  lines[1] = line(1, true, {verdict("A (1.1)", "holds", 0.1), verdict("B (1.2)", "violated", -0.5, 0.01, 1.5, 1.5),
                            verdict("C (1.3)", "not applicable", 0)});
  lines[2] = line(2, true, {verdict("A (1.1)", "holds within tolerance", -0.005), verdict("B (1.2)", "holds", 0.3),
                            verdict("C (1.3)", "not applicable", 0)});
  const auto claims = analysis::campaign_claims(lines);
  ASSERT_EQ(claims.size(), 3u);
  EXPECT_EQ(claims[0].outcome, core::ClaimOutcome::kHoldsWithinTolerance);
  EXPECT_EQ(claims[0].worst_margin, -0.005);
  EXPECT_EQ(claims[0].worst_run, 2);
  EXPECT_EQ(claims[0].runs_checked, 3);
  EXPECT_EQ(claims[1].outcome, core::ClaimOutcome::kExceeded);
  EXPECT_EQ(claims[1].worst_run, 1);
  EXPECT_EQ(claims[1].bound, 1);          // the smallest bound seen
  EXPECT_EQ(claims[1].worst_ratio, 1.5);  // the largest ratio seen
  EXPECT_EQ(claims[2].outcome, core::ClaimOutcome::kNotChecked);
  EXPECT_EQ(claims[2].runs_checked, 0);
  EXPECT_EQ(claims[2].runs_unreached, 3);
  EXPECT_EQ(analysis::not_checked(claims), 1);
  // The JSON round trip keeps every field the renderings use.
  const auto back = analysis::claims_from_json(analysis::claims_json(claims));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].outcome, core::ClaimOutcome::kExceeded);
  EXPECT_EQ(back[2].reason, claims[2].reason);
  EXPECT_EQ(back[0].worst_margin, -0.005);
  // Exit code: 2 for the unchecked claim (the exceeded one would give 1), 1 with --allow-unchecked.
  json summary = {{"bound_violations", 1}, {"assumption_violations", 0}, {"claims_not_checked", 1}};
  EXPECT_EQ(analysis::campaign_exit_code(summary, false), 2);
  EXPECT_EQ(analysis::campaign_exit_code(summary, true), 1);
  summary["bound_violations"] = 0;
  EXPECT_EQ(analysis::campaign_exit_code(summary, true), 0);
  // A claim reached only by runs whose assumptions failed verifies nothing either.
  std::map<int, json> failed;
  failed[0] = line(0, false, {verdict("A (1.1)", "assumption violated", 0.2)});
  EXPECT_EQ(analysis::campaign_claims(failed)[0].outcome, core::ClaimOutcome::kAssumptionViolated);
}

TEST(Claims, ALineReadBackIsValidated) {
  const std::vector<analysis::LineKey> none;
  const json good = line(1, true, {verdict("A (1.1)", "holds", 0.2)});
  EXPECT_NO_THROW(analysis::validate_run_line(good, "f:1", "c0", 4, none));
  auto refused = [&](json l, const std::string& word) {
    try {
      analysis::validate_run_line(l, "f:7", "c0", 4, {{"collided", json::value_t::boolean}});
      ADD_FAILURE() << "accepted: " << l.dump();
    } catch (const core::InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find("f:7"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  json l = good;
  l["collided"] = false;
  EXPECT_NO_THROW(analysis::validate_run_line(l, "f:1", "c0", 4, {{"collided", json::value_t::boolean}}));
  refused(good, "`collided` is missing");
  l["verdicts"][0]["margin"] = -5;
  refused(l, "contradicts `margin` = -5");
  l = good, l["collided"] = false, l["index"] = 4;
  refused(l, "[0, 4)");
  l["index"] = -1;
  refused(l, "[0, 4)");
  l["index"] = 18446744073709551615ULL;
  refused(l, "[0, 4)");
  l = good, l["collided"] = false, l["passed"] = false;
  refused(l, "`passed` = false contradicts");
  l = good, l["collided"] = false, l["verdicts"][0]["outcome"] = "violated";
  refused(l, "contradicts");   // violated with a margin >= 0
  l = good, l["collided"] = false, l["assumptions_hold"] = false, l["passed"] = false;
  refused(l, "whose `assumptions_hold` is false");
  l = good, l["collided"] = false, l["verdicts"][0]["tolerance"] = "x";
  refused(l, "`tolerance` = \"x\" must be a number");
}

// A Chapter 2 check is a claim too: no run checked is never a pass (exit 2), exceeded is 1.
TEST(Claims, AMethodCheckNoRunCheckedIsNotAPass) {
  analysis::MethodCheck c{"unit vector", "reaching time", "(2.39)", 0, 0, 0, ""};
  EXPECT_EQ(analysis::claim_of(c).outcome, core::ClaimOutcome::kNotChecked);
  const json none = json::array({analysis::to_json(c)});
  EXPECT_EQ(analysis::checks_exit_code(none), 2);
  const auto suite = analysis::junit_of_claims("x", analysis::checks_section_claims(none, 1));
  ASSERT_EQ(suite.cases.size(), 1u);
  EXPECT_TRUE(suite.cases[0].skipped);
  EXPECT_FALSE(suite.cases[0].failed);
  analysis::count(c, 0.5, 1, 0);
  EXPECT_EQ(analysis::claim_of(c).outcome, core::ClaimOutcome::kHolds);
  EXPECT_EQ(analysis::checks_exit_code(json::array({analysis::to_json(c)})), 0);
  analysis::count(c, 1.5, 1, 0.1);
  EXPECT_EQ(analysis::claim_of(c).outcome, core::ClaimOutcome::kExceeded);
  EXPECT_EQ(analysis::checks_exit_code(json::array({analysis::to_json(c)})), 1);
  EXPECT_EQ(analysis::method_check_from_json(analysis::to_json(c)).violations, 1);
}

// A section's claims: every outcome gives the exit code and JUnit case docs/cli.md's table states, a
// negative control passes only when caught, and the JSON the report reads back is the list written.
TEST(SectionClaims, OutcomesExitCodesAndJunitFollowTheClaims) {
  using analysis::SectionClaim;
  using core::ClaimOutcome;
  auto one = [](ClaimOutcome o, bool negative = false) {
    SectionClaim c = analysis::decided_claim("x <= 1", "(9.9)", o, "measured", "1 run");
    c.negative_control = negative;
    return c;
  };
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kHolds), one(ClaimOutcome::kHoldsWithinTolerance)}), 0);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kHolds), one(ClaimOutcome::kExceeded)}), 1);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kExceeded), one(ClaimOutcome::kNotChecked)}), 2);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kNotCertified)}), 2);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kAssumptionViolated)}), 2);
  // A negative control: caught (exceeded, or its assumptions violated) passes; holding is a failure.
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kExceeded, true), one(ClaimOutcome::kAssumptionViolated, true)}), 0);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kHolds, true)}), 1);
  EXPECT_EQ(analysis::claims_exit_code("s", {one(ClaimOutcome::kNotChecked, true)}), 1);

  const std::vector<SectionClaim> list = {one(ClaimOutcome::kHolds), one(ClaimOutcome::kExceeded), one(ClaimOutcome::kNotChecked),
                                          one(ClaimOutcome::kHolds, true), one(ClaimOutcome::kExceeded, true)};
  const auto back = analysis::section_claims_from_json(analysis::section_claims_json(list));
  ASSERT_EQ(back.size(), list.size());
  for (std::size_t k = 0; k < list.size(); ++k) {
    EXPECT_EQ(back[k].claim.outcome, list[k].claim.outcome) << k;
    EXPECT_EQ(back[k].negative_control, list[k].negative_control) << k;
    EXPECT_EQ(back[k].claim.id, "x <= 1 (9.9)");
    EXPECT_EQ(back[k].measured, "measured");
  }
  const auto suite = analysis::junit_of_claims("s", back);
  const bool failed[] = {false, true, false, true, false}, skipped[] = {false, false, true, false, false};
  for (std::size_t k = 0; k < list.size(); ++k) {
    EXPECT_EQ(suite.cases[k].failed, failed[k]) << k;
    EXPECT_EQ(suite.cases[k].skipped, skipped[k]) << k;
  }
  EXPECT_EQ(suite.cases[3].name, "negative control: x <= 1 (9.9)");
}

// A campaign whose claims held on an uncertified supremum is not certified, never a pass; the
// summary's assumption count is a claim of its own.
TEST(SectionClaims, ACampaignOnAnUncertifiedBoundIsNotCertified) {
  std::map<int, json> lines = {{0, line(0, true, {verdict("|er| <= er_M (5.118)", "holds", 0.2)})},
                               {1, line(1, false, {verdict("|er| <= er_M (5.118)", "holds", 0.1)})}};
  json summary = {{"runs", 2}, {"seed", 7}, {"assumption_violations", 1}, {"bound_violations", 0},
                  {"claims", analysis::claims_json(analysis::campaign_claims(lines))}};
  auto claims = analysis::campaign_section_claims(summary, true);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_EQ(claims[0].claim.outcome, core::ClaimOutcome::kHolds);
  EXPECT_EQ(claims[0].checked_by, "1 of 2 runs, campaign seed 7");
  EXPECT_EQ(claims[1].claim.outcome, core::ClaimOutcome::kAssumptionViolated);   // 1 of 2 runs
  claims = analysis::campaign_section_claims(summary, false, "Psi_M below the certified sup");
  EXPECT_EQ(claims[0].claim.outcome, core::ClaimOutcome::kNotCertified);
  EXPECT_EQ(claims[0].claim.reason, "Psi_M below the certified sup");
  EXPECT_TRUE(claims[0].skipped());
  // The negative control of that campaign: an assumption violation counts as caught.
  EXPECT_TRUE(analysis::negative_campaign_claim(summary).passes());
  summary["assumption_violations"] = 0;
  EXPECT_FALSE(analysis::negative_campaign_claim(summary).passes());
}

// A falsification whose every simulation had its assumptions fail verified nothing: not a pass.
TEST(SectionClaims, AFalsificationOfRunsThatAllFailedTheirAssumptionsIsNotAPass) {
  analysis::SearchResult search, random;
  search.worst.value = random.worst.value = std::numeric_limits<double>::infinity();
  search.simulations = random.simulations = 5;
  auto c = analysis::falsification_claim("esch", "the box", search, random, 3);
  EXPECT_EQ(c.claim.outcome, core::ClaimOutcome::kAssumptionViolated);
  EXPECT_FALSE(c.passes());
  random.worst.value = 0.25;
  EXPECT_EQ(analysis::falsification_claim("esch", "the box", search, random, 3).claim.outcome, core::ClaimOutcome::kHolds);
  random.first_violation = 2, random.worst.value = -0.1;
  c = analysis::falsification_claim("esch", "the box", search, random, 3);
  EXPECT_EQ(c.claim.outcome, core::ClaimOutcome::kExceeded);
  EXPECT_EQ(c.checked_by, "5 + 5 simulations, seed 3");
}
