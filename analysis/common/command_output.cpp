#include "analysis/common/command_output.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/junit.hpp"
#include "analysis/common/monitor.hpp"
#include "analysis/common/output_files.hpp"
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
    std::cout << out.dump(2) << "\n";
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

void require_meaningful(const std::vector<std::string>& coarse, double dt, bool accepted) {
  for (const auto& line : coarse) std::cerr << "not meaningful at this dt: " << line << "\n";
  if (coarse.empty() || accepted) return;
  throw core::InvalidParameter(fmt::format(
      "simulation.dt_s = {} s: {} check(s) have a discretization tolerance above {} x the bound they "
      "check (listed above), so they cannot tell a held bound from a violated one; lower dt_s or pass "
      "--accept-coarse-dt",
      dt, coarse.size(), kMeaningfulFraction));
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

int finish_campaign(nlohmann::json& summary, const CommandOptions& o, unsigned long long seed) {
  summary["seed_source"] = o.seed ? "--seed" : "campaign.seed";
  if (!o.json.empty()) write_json(summary, o.json);
  if (!o.campaign.out_dir.empty()) write_json(summary, o.campaign.out_dir + "/summary.json");
  if (!o.junit.empty()) write_junit({junit_of_campaign(summary.value("scenario", std::string("campaign")), summary)}, o.junit);
  if (o.json != "-") {
    std::cout << fmt::format("seed {} ({}); {} runs: {} passed, {} bound violations, {} assumption violations\n", seed,
                             summary["seed_source"].get<std::string>(), summary["runs"].get<int>(),
                             summary["runs_passed"].get<int>(), summary["bound_violations"].get<int>(),
                             summary["assumption_violations"].get<int>());
    for (const auto& [property, w] : summary["worst"].items())
      std::cout << fmt::format("  worst margin {:.4g} {} (tolerance {:.3g} {}, run {}): {}\n", w["margin"].get<double>(),
                               w["unit"].get<std::string>(), w["tolerance"].get<double>(), w["unit"].get<std::string>(),
                               w["run"].get<int>(), property);
    const auto& r = summary["worst_robustness"];
    if (!r.is_null())
      std::cout << fmt::format("  worst robustness {:.4g} (margin / bound; < 0 exceeded), run {}: {}\n",
                               r["value"].get<double>(), r["run"].get<int>(), r["property"].get<std::string>());
  }
  return campaign_exit_code(summary);
}

int campaign_exit_code(const nlohmann::json& summary) {
  const int violations = summary.at("bound_violations").get<int>();
  const int not_applicable = summary.at("assumption_violations").get<int>();
  if (violations > 0)
    std::cerr << fmt::format("smcverify: a bound was exceeded in {} applicable run(s)\n", violations);
  if (not_applicable > 0)
    std::cerr << fmt::format("smcverify: {} run(s) had their assumptions violated: they verify nothing\n",
                             not_applicable);
  return not_applicable > 0 ? 2 : violations > 0 ? 1 : 0;
}

}  // namespace smcv::analysis
