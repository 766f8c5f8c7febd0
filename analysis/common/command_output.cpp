#include "analysis/common/command_output.hpp"

#include <cctype>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/monitor.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/section_claims.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

nlohmann::json with_versions(nlohmann::json j) {
  if (j.is_object()) {
    if (!j.contains("format_version")) j["format_version"] = kOutputFormatVersion;
    j["suite_version"] = SMCV_VERSION;
  }
  return j;
}

void write_json(const nlohmann::json& j, const std::string& target) {
  const nlohmann::json out = with_versions(j);
  if (target == "-") {
    write_stdout(out.dump(2) + "\n");
  } else {
    write_text(target, out.dump(2) + "\n", "--json");
  }
}

void require_hypotheses(const std::vector<core::Hypothesis>& hs) {
  for (const auto& h : hs)
    if (!h.holds)
      std::cerr << fmt::format("hypothesis violated: {} {}: {}{}\n", h.id, h.equation, h.detail,
                               h.remedy.empty() ? "" : "; to satisfy it: " + h.remedy);
  core::require_all(hs);
}

void require_meaningful(const std::vector<std::string>& coarse, const std::string& dt_key, double dt, bool accepted) {
  for (const auto& line : coarse) std::cerr << "not meaningful at this dt: " << line << "\n";
  if (coarse.empty() || accepted) return;
  throw core::InvalidParameter(fmt::format(
      "{} = {} s: {} check(s) have a discretization tolerance above {} x the bound they "
      "check (listed above), so they cannot tell a held bound from a violated one; lower {} or pass "
      "--accept-coarse-dt",
      dt_key, dt, coarse.size(), kMeaningfulFraction, dt_key));
}

std::string verdict_line(const core::Verdict& v, int width) {
  std::string outcome = core::to_string(v.outcome);
  if (v.outcome == core::Outcome::kHoldsWithinTolerance)
    outcome = fmt::format("{} {:.3g} {}", outcome, v.tolerance, v.unit);
  return fmt::format("{:<{}} {:<36} margin {:.4g} {} (tolerance {:.3g} {} = {}{})\n", v.property, width, outcome,
                     v.margin, v.unit, v.tolerance, v.unit, v.tolerance_rule,
                     v.meaningful ? "" : ", NOT meaningful at this dt");
}

int run_exit_code(bool assumptions_hold, bool passed) {
  if (!assumptions_hold) {
    std::cerr << "smcverify: the run's assumptions were violated: it verifies nothing (exit 2)\n";
    return 2;
  }
  return passed ? 0 : 1;
}

int unsafe_exit_code(int code, bool hypotheses_hold) {
  if (hypotheses_hold) return code;
  std::cerr << "smcverify: --allow-unsafe let it run with a hypothesis violated (above): its results verify nothing "
               "(exit 2)\n";
  return 2;
}

std::string claim_line(const core::Claim& c) {
  std::string outcome = core::to_string(c.outcome);
  if (!c.passes()) for (auto& ch : outcome) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (c.runs_checked == 0)
    return fmt::format("  {:<24} {} ({} runs not reaching it, {} with assumptions violated): {}\n", outcome, c.reason,
                       c.runs_unreached, c.runs_assumption_failed, c.id);
  return fmt::format("  {:<24} worst margin {} {} (tolerance {} {}, run {}), checked by {} of {} runs: {}\n", outcome,
                     fmt::format("{:.4g}", c.worst_margin), c.unit, fmt::format("{:.3g}", c.tolerance), c.unit, c.worst_run, c.runs_checked,
                     c.runs_checked + c.runs_unreached + c.runs_assumption_failed, c.id);
}

int finish_campaign(nlohmann::json& summary, const VerifyArgs& o, unsigned long long seed) {
  summary["seed_source"] = o.seed ? "--seed" : "campaign.seed";
  if (!o.json.empty()) write_json(summary, o.json);
  if (!o.campaign.out_dir.empty()) write_json(summary, o.campaign.out_dir + "/summary.json");
  if (!o.junit.empty()) write_junit({junit_of_claims(summary.value("scenario", std::string("campaign")), campaign_section_claims(summary))}, o.junit);
  if (o.json != "-") {
    std::string text = fmt::format("seed {} ({}); {} runs: {} passed, {} bound violations, {} assumption violations; "
                                   "{} claims, {} not checked\n", seed, summary["seed_source"].get<std::string>(),
                                   summary["runs"].get<int>(), summary["runs_passed"].get<int>(),
                                   summary["bound_violations"].get<int>(), summary["assumption_violations"].get<int>(),
                                   summary["claims"].size(), summary["claims_not_checked"].get<int>());
    for (const auto& c : claims_from_json(summary["claims"])) text += claim_line(c);
    const auto& r = summary["worst_robustness"];
    if (!r.is_null())
      text += fmt::format("  worst robustness {} (margin / bound; < 0 exceeded), run {}: {}\n", fmt::format("{:.4g}", r["value"].get<double>()),
                          r["run"].get<int>(), r["property"].get<std::string>());
    write_stdout(text);
  }
  return campaign_exit_code(summary, o.allow_unchecked);
}

int campaign_exit_code(const nlohmann::json& summary, bool allow_unchecked) {
  const int violations = summary.at("bound_violations").get<int>();
  const int not_applicable = summary.at("assumption_violations").get<int>();
  const int unchecked = summary.at("claims_not_checked").get<int>();
  if (violations > 0)
    std::cerr << fmt::format("smcverify: a bound was exceeded in {} applicable run(s)\n", violations);
  if (not_applicable > 0)
    std::cerr << fmt::format("smcverify: {} run(s) had their assumptions violated: they verify nothing\n",
                             not_applicable);
  if (unchecked > 0)
    std::cerr << fmt::format("smcverify: {} claim(s) were checked by no run (listed above as NOT CHECKED): a claim no "
                             "run checked is not a pass; run more runs, or longer ones, so that some reach them{}\n",
                             unchecked, allow_unchecked ? " (--allow-unchecked: the exit code follows the rest)"
                                                        : ", or pass --allow-unchecked");
  if (not_applicable > 0 || (unchecked > 0 && !allow_unchecked)) return 2;
  return violations > 0 ? 1 : 0;
}

}  // namespace smcv::analysis
