// smcverify: bounds | simulate | verify | report (DESIGN.md, "The CLI").
// Exit codes: 0 all holds, 1 a bound was exceeded, 2 bad input or violated hypothesis,
// 3 internal error.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/campaign.hpp"
#include "analysis/json_output.hpp"
#include "analysis/report.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {

void write_json(const nlohmann::json& j, const std::string& target) {
  if (target == "-") {
    std::cout << j.dump(2) << "\n";
  } else {
    std::ofstream(target) << j.dump(2) << "\n";
  }
}

void print_hypotheses(const std::vector<core::Hypothesis>& hs) {
  for (const auto& h : hs)
    if (!h.holds) std::cerr << fmt::format("hypothesis violated: {} {}: {}\n", h.id, h.equation, h.detail);
}

// A violated hypothesis is bad input (exit 2) with the equation named.
void require(const std::vector<core::Hypothesis>& hs) {
  print_hypotheses(hs);
  core::require_all(hs);
}

int cmd_bounds(const std::string& path, const std::string& json) {
  const auto s = analysis::load_scenario(path);
  const auto b = analysis::compute_bounds(s);
  if (!json.empty()) write_json(analysis::bounds_json(s, b), json);
  require(b.hypotheses);
  if (json != "-") {
    for (const auto& seg : b.segments)
      for (int j = 0; j < 2; ++j) {
        const auto& r = seg.joints[j];
        std::cout << fmt::format(
            "{}->{} joint {}: sigma_r_M {:.4f}  er_M {:.6g} rad  er_M* {:.6g} rad  tau1 {:.3f} s  "
            "tau2 {:.3f} s  tf {:.3f} s  |q'| <= {:.6g} rad/s\n",
            seg.from, seg.to, j + 1, r.sigma_r_M.value, r.er_M.value, r.er_M_star.value,
            r.tau1.value, r.tau2.value, r.tf.value, r.ydot_bound.value);
      }
    for (int j = 0; j < 2; ++j)
      std::cout << fmt::format("sup |Psi_{}| in [{:.6g}, {:.6g}], assumed Psi_M = {}{}\n", j + 1,
                               b.psi.lower[j], b.psi.upper[j], s.joints[j].Psi_M,
                               b.psi_certified ? "" : " (applicability NOT certified)");
  }
  return 0;
}

int cmd_simulate(const std::string& path, const std::string& json, const std::string& csv) {
  const auto s = analysis::load_scenario(path);
  const auto b = analysis::compute_bounds(s);
  require(b.hypotheses);
  const auto r = analysis::simulate(s, b, analysis::nominal_setup(s), csv.empty() ? 0 : 10);
  if (!csv.empty()) analysis::write_trace_csv(r, csv);
  if (!json.empty()) write_json(analysis::run_json(r), json);
  if (json != "-")
    for (const auto& v : r.verdicts)
      std::cout << fmt::format("{:<55} {:<20} margin {:.4g} (tolerance {:.3g})\n", v.property,
                               core::to_string(v.outcome), v.margin, v.tolerance);
  return r.passed() ? 0 : 1;
}

int cmd_verify(const std::string& path, analysis::CampaignOptions o, const std::string& json,
               const std::string& shard) {
  if (!shard.empty()) {
    int k = 0, n = 0;
    if (std::sscanf(shard.c_str(), "%d/%d", &k, &n) != 2)
      throw core::InvalidParameter(fmt::format("--shard '{}': expected K/N", shard));
    o.shard_index = k - 1;
    o.shard_count = n;
  }
  const auto s = analysis::load_scenario(path);
  const auto summary = analysis::run_campaign(s, o);
  if (!json.empty()) write_json(summary, json);
  if (!o.out_dir.empty()) write_json(summary, o.out_dir + "/summary.json");
  if (json != "-")
    std::cout << fmt::format("{} runs: {} passed, {} bound violations, {} assumption violations\n",
                             summary["runs"].get<int>(), summary["passed"].get<int>(),
                             summary["bound_violations"].get<int>(),
                             summary["assumption_violations"].get<int>());
  return summary["bound_violations"].get<int>() == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"smcverify: constrained sliding mode control, bounds certified and verified"};
  app.require_subcommand(1);
  std::string scenario, json, csv, out_dir = "out/report", shard;
  std::vector<std::string> scenarios;
  analysis::CampaignOptions campaign;
  bool quiet = false;
  int report_runs = 32;

  auto* bounds = app.add_subcommand("bounds", "theorem bounds only, no simulation");
  bounds->add_option("scenario", scenario, "scenario YAML")->required();
  bounds->add_option("--json", json, "write JSON to FILE ('-' for stdout)");

  auto* simulate = app.add_subcommand("simulate", "one run, its trace and its verdicts");
  simulate->add_option("scenario", scenario, "scenario YAML")->required();
  simulate->add_option("--json", json, "write JSON to FILE ('-' for stdout)");
  simulate->add_option("--csv", csv, "write the trace as CSV");

  auto* verify = app.add_subcommand("verify", "Monte-Carlo campaign against the bounds");
  verify->add_option("scenario", scenario, "scenario YAML")->required();
  verify->add_option("--runs", campaign.runs, "number of runs")->required();
  verify->add_option("--threads", campaign.threads, "worker threads");
  verify->add_option("--seed", campaign.seed, "campaign seed");
  verify->add_option("--shard", shard, "K/N: run every N-th run starting at K");
  verify->add_option("--out", campaign.out_dir, "directory for runs.jsonl and summary.json");
  verify->add_flag("--resume", campaign.resume, "keep finished runs of DIR/runs.jsonl");
  verify->add_option("--json", json, "write the summary JSON to FILE ('-' for stdout)");
  verify->add_flag("--quiet", quiet, "no progress on stderr");

  auto* report = app.add_subcommand("report", "bounds, simulations and campaigns as a report");
  report->add_option("scenarios", scenarios, "scenario YAMLs (default: the built-in ones)");
  report->add_option("--out", out_dir, "output directory");
  report->add_option("--runs", report_runs, "campaign runs per scenario");
  report->add_flag("--quiet", quiet, "no progress on stderr");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*bounds) return cmd_bounds(scenario, json);
    if (*simulate) return cmd_simulate(scenario, json, csv);
    if (*verify) {
      campaign.progress = !quiet;
      return cmd_verify(scenario, campaign, json, shard);
    }
    if (*report) return analysis::write_report(scenarios, out_dir, report_runs, !quiet);
  } catch (const core::InvalidParameter& e) {
    std::cerr << "smcverify: invalid input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "smcverify: internal error: " << e.what() << "\n";
    return 3;
  }
  return 3;
}
