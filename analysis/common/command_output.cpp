#include "analysis/common/command_output.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"

namespace smcv::analysis {

void write_json(const nlohmann::json& j, const std::string& target) {
  if (target == "-") {
    std::cout << j.dump(2) << "\n";
  } else {
    write_text(target, j.dump(2) + "\n", "--json");
  }
}

void require_hypotheses(const std::vector<core::Hypothesis>& hs) {
  for (const auto& h : hs)
    if (!h.holds) std::cerr << fmt::format("hypothesis violated: {} {}: {}\n", h.id, h.equation, h.detail);
  core::require_all(hs);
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
  if (o.json != "-")
    std::cout << fmt::format("seed {} ({}); {} runs: {} passed, {} bound violations, {} assumption violations\n", seed,
                             summary["seed_source"].get<std::string>(), summary["runs"].get<int>(),
                             summary["passed"].get<int>(), summary["bound_violations"].get<int>(),
                             summary["assumption_violations"].get<int>());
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
