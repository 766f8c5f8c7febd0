#include "analysis/studies/sliding_methods/study.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/sliding_methods/discretization_comparison.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "analysis/studies/sliding_methods/report.hpp"
#include "analysis/studies/sliding_methods/scenario.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {
int cmd_verify(const VerifyArgs& o) {
  require_in_memory_campaign(o, "sliding_methods", "runs per method");
  const auto s = load_sliding_methods_scenario(o.scenario);
  const unsigned long long seed = o.seed.value_or(s.seed);
  const auto j = sliding_methods_json(s, seed, o.campaign.runs);
  if (!o.json.empty()) write_json(j, o.json);
  if (!o.junit.empty()) write_junit({junit_of_claims(s.name, checks_section_claims(j["checks"], seed))}, o.junit);
  if (o.json != "-") {
    std::cout << fmt::format("{}: seed {}, {} runs per method\n", s.name, seed, o.campaign.runs);
    for (const auto& c : j["checks"])
      std::cout << fmt::format("  {:<32} {:<28} {:<14} {:>5} runs {:>4} violations, worst / bound {:.3g}{}\n",
                               c["method"].get<std::string>(), c["claim"].get<std::string>(),
                               c["equation"].get<std::string>(), c["runs"].get<int>(), c["violations"].get<int>(),
                               c["worst_ratio"].get<double>(),
                               c["note"].get<std::string>().empty() ? "" : "; " + c["note"].get<std::string>());
  }
  return checks_exit_code(j["checks"]);
}

}  // namespace

Study sliding_methods_study() {
  Study s;
  s.kind = "sliding_methods";
  s.validate = [](const std::string& path, long long) { load_sliding_methods_scenario(path); };
  s.schema = sliding_methods_schema;
  s.title = "Chapter 2: sliding-mode methods with their bounds checked";
  s.builtin_scenarios = {"sliding_methods.yaml"};
  s.verify = cmd_verify;
  s.report_section = [](const std::string& path, const ReportContext& c, int&) { return sliding_methods_section(path, c); };
  s.report_document = sliding_methods_document;
  return s;
}

}  // namespace smcv::analysis
