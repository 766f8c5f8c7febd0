#include "analysis/studies/sliding_observers/study.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/sliding_observers/named_examples.hpp"
#include "analysis/studies/sliding_observers/observer_checks.hpp"
#include "analysis/studies/sliding_observers/report.hpp"
#include "analysis/studies/sliding_observers/scenario.hpp"

namespace smcv::analysis {

namespace {
int cmd_verify(const VerifyArgs& o) {
  require_in_memory_campaign(o, "sliding_observers", "runs per observer");
  const auto s = load_sliding_observers_scenario(o.scenario, o.max_steps);
  const unsigned long long seed = o.seed.value_or(s.seed);
  const auto j = sliding_observers_json(s, seed, o.campaign.runs, o.progress);
  if (!o.json.empty()) write_json(j, o.json);
  if (!o.junit.empty()) write_junit({junit_of_claims(s.name, checks_section_claims(j["checks"], seed))}, o.junit);
  if (o.json != "-") {
    std::cout << fmt::format("{}: seed {}, {} runs per observer\n", s.name, seed, o.campaign.runs);
    for (const auto& c : j["checks"])
      std::cout << fmt::format("  {:<44} {:<46} {:>4} runs {:>3} violations, worst / bound {:.3g}; {}\n",
                               c["method"].get<std::string>(), c["claim"].get<std::string>(), c["runs"].get<int>(),
                               c["violations"].get<int>(), c["worst_ratio"].get<double>(), c["note"].get<std::string>());
    std::cout << "  differentiator exponents (order n, derivative i: tau theory / Taylor-term fit / plain Euler fit, the same for eps):\n";
    for (const auto& r : j["exponents"])
      std::cout << fmt::format("    n = {}, i = {}: {:g} / {:.2f} / {:.2f}, {:.3f} / {:.3f} / {:.3f}\n", r["order"].get<int>(),
                               r["derivative"].get<int>(), r["theory_tau"].get<double>(), r["measured_tau"].get<double>(),
                               r["euler_tau"].get<double>(), r["theory_noise"].get<double>(), r["measured_noise"].get<double>(),
                               r["euler_noise"].get<double>());
  }
  return checks_exit_code(j["checks"]);
}

// The named examples: final errors in JSON, every trace in --csv (observer, t, error).
int cmd_simulate(const SimulateArgs& o) {
  const auto s = load_sliding_observers_scenario(o.scenario, o.max_steps);
  const auto traces = named_example_traces(s.system, s.observers, s.designs, 10, o.csv.empty() ? 1000 : 10);
  nlohmann::json j = {{"kind", "sliding_observers"}, {"examples", nlohmann::json::array()}};
  for (const auto& tr : traces) {
    // The first sample from which the error stays below 1e-3 of its start; null when the run ends above it.
    std::size_t from = 0;
    for (std::size_t k = 0; k < tr.t.size(); ++k)
      if (!(tr.error[k] <= 1e-3 * tr.error.front())) from = k + 1;
    j["examples"].push_back({{"observer", tr.observer}, {"dt", tr.dt}, {"initial_error", tr.error.front()},
                             {"final_error", tr.error.back()}, {"end_s", tr.t.back()},
                             {"settled_to_1e-3_at_s", from < tr.t.size() ? nlohmann::json(tr.t[from]) : nlohmann::json(nullptr)}});
  }
  if (!o.csv.empty()) {
    std::ostringstream f;
    f << "observer,t_s,error\n";
    for (const auto& tr : traces)
      for (std::size_t k = 0; k < tr.t.size(); ++k) f << '"' << tr.observer << "\"," << tr.t[k] << ',' << tr.error[k] << '\n';
    write_text(o.csv, f.str(), "--csv");
  }
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-")
    for (const auto& e : j["examples"]) {
      const auto& at = e["settled_to_1e-3_at_s"];
      std::cout << fmt::format("{:<38} error {:.3g} -> {:.3g}, {}\n", e["observer"].get<std::string>(),
                               e["initial_error"].get<double>(), e["final_error"].get<double>(),
                               at.is_null() ? fmt::format("not below 1e-3 of its start by the run's end, t = {:.3g} s", e["end_s"].get<double>())
                                            : fmt::format("below 1e-3 of its start from t = {:.3g} s on", at.get<double>()));
    }
  return 0;
}

}  // namespace

Study sliding_observers_study() {
  Study s;
  s.kind = "sliding_observers";
  s.schema = sliding_observers_schema;
  s.validate = [](const std::string& path, long long max_steps) { load_sliding_observers_scenario(path, max_steps); };
  s.title = "Chapter 2, Section 2.2: sliding-mode observers and Levant's differentiator";
  s.builtin_scenarios = {"sliding_observers.yaml"};
  s.verify = cmd_verify;
  s.simulate = cmd_simulate;
  s.report_section = [](const std::string& path, const ReportContext& c, int&) { return sliding_observers_section(path, c); };
  s.report_document = sliding_observers_document;
  return s;
}

}  // namespace smcv::analysis
