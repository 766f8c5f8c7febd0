// smcverify: bounds | simulate | verify | report (DESIGN.md, "The CLI").
// Exit codes: 0 all holds, 1 a bound was exceeded, 2 bad input or violated hypothesis,
// 3 internal error.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/campaign.hpp"
#include "analysis/filter_tuning.hpp"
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

// Safety scenarios: every hypothesis is required; with --allow-unsafe the stop-zone size
// condition (5.228) may fail (the negative control), loudly.
void require_safety(const std::vector<core::Hypothesis>& hs, bool allow_unsafe) {
  std::vector<core::Hypothesis> required;
  for (const auto& h : hs) {
    if (allow_unsafe && h.equation == std::string("(5.228)")) {
      if (!h.holds)
        std::cerr << fmt::format("smcverify: --allow-unsafe: {} {} does not hold ({}); Theorem 20 does "
                                 "not apply, runs are reported as assumption violated\n", h.id, h.equation, h.detail);
      continue;
    }
    required.push_back(h);
  }
  require(required);
}

int cmd_safety_bounds(const analysis::Scenario& s, const std::string& json, bool allow_unsafe) {
  const auto b = analysis::compute_safety_bounds(s);
  if (!json.empty()) write_json(analysis::safety_bounds_json(s, b), json);
  require_safety(b.hypotheses, allow_unsafe);
  if (json == "-") return 0;
  const auto& t = b.theorem;
  const double deg = 180 / std::numbers::pi;
  std::cout << fmt::format(
      "q'_M {:.6g} deg/s (5.230)  speed at collision <= {:.6g} m/s (5.229)\n"
      "tau {:.6g} s (5.232), {:.6g} s (5.244)  b required {:.6g} m (5.228), b = {} m\n"
      "er_M {:.6g} deg (5.236)  largest admissible v_oc,M for this b {:.6g} m/s, limited by {}\n",
      t.qdot_M.value * deg, t.v_collision.value, t.tau.value, t.tau_proof.value, t.b_required.value,
      s.safety->b, t.er_M.value * deg, t.v_max_admissible, t.v_max_binding);
  for (int j = 0; j < 2; ++j)
    std::cout << fmt::format("sup |Psi_{}| in [{:.6g}, {:.6g}], assumed Psi_M = {}{}\n", j + 1,
                             b.psi.lower[j], b.psi.upper[j], s.joints[j].Psi_M,
                             b.psi_certified ? "" : " (applicability NOT certified)");
  return 0;
}

// The scenario, with the stop-zone size overridden by --b-m when given.
analysis::Scenario load(const std::string& path, std::optional<double> b_override) {
  auto s = analysis::load_scenario(path);
  return b_override ? analysis::with_stop_zone_size(s, *b_override) : s;
}

int cmd_bounds(const std::string& path, std::optional<double> b_m, const std::string& json, bool allow_unsafe) {
  const auto s = load(path, b_m);
  if (s.safety) return cmd_safety_bounds(s, json, allow_unsafe);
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

int cmd_safety_simulate(const analysis::Scenario& s, const std::string& json, const std::string& csv,
                        bool allow_unsafe) {
  const auto b = analysis::compute_safety_bounds(s);
  require_safety(b.hypotheses, allow_unsafe);
  const auto r = analysis::simulate_safety(s, b, analysis::nominal_safety_setup(s), csv.empty() ? 0 : 20);
  if (!csv.empty()) analysis::write_safety_trace_csv(r, csv);
  if (!json.empty()) write_json(analysis::safety_run_json(r), json);
  if (json != "-") {
    for (const auto& v : r.verdicts)
      std::cout << fmt::format("{:<75} {:<20} margin {:.4g} (tolerance {:.3g})\n", v.property,
                               core::to_string(v.outcome), v.margin, v.tolerance);
    std::cout << fmt::format("collision: {}, worst speed {:.4g} m/s; longest stay in S {:.3f} s; end {:.3f} s\n",
                             r.collided ? "yes" : "no", r.worst_collision_speed, r.longest_stay_s, r.end_s);
  }
  return r.passed() ? 0 : 1;
}

int cmd_simulate(const std::string& path, std::optional<double> b_m, const std::string& json, const std::string& csv,
                 bool allow_unsafe) {
  const auto s = load(path, b_m);
  if (s.safety) return cmd_safety_simulate(s, json, csv, allow_unsafe);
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

int cmd_verify(const std::string& path, std::optional<double> b_m, analysis::CampaignOptions o, const std::string& json,
               const std::string& shard, bool allow_unsafe) {
  if (!shard.empty()) {
    int k = 0, n = 0;
    if (std::sscanf(shard.c_str(), "%d/%d", &k, &n) != 2)
      throw core::InvalidParameter(fmt::format("--shard '{}': expected K/N", shard));
    o.shard_index = k - 1;
    o.shard_count = n;
  }
  const auto s = load(path, b_m);
  nlohmann::json summary;
  if (s.safety) {
    const auto c = analysis::campaign_view(s);
    const auto b = analysis::compute_safety_bounds(c);
    require_safety(b.hypotheses, allow_unsafe);
    summary = analysis::run_safety_campaign(c, b, o);
  } else {
    summary = analysis::run_campaign(s, o);
  }
  if (!json.empty()) write_json(summary, json);
  if (!o.out_dir.empty()) write_json(summary, o.out_dir + "/summary.json");
  if (json != "-")
    std::cout << fmt::format("{} runs: {} passed, {} bound violations, {} assumption violations\n",
                             summary["runs"].get<int>(), summary["passed"].get<int>(),
                             summary["bound_violations"].get<int>(),
                             summary["assumption_violations"].get<int>());
  if (s.safety && json != "-")
    std::cout << fmt::format("{} runs with a collision, {} above the bound {:.4g} m/s; worst collision speed {:.4g} m/s\n",
                             summary["collisions"].get<int>(), summary["collisions_above_bound"].get<int>(),
                             summary["v_collision_bound_m_s"].get<double>(),
                             summary["worst_collision_speed_m_s"].get<double>());
  const bool above = s.safety && summary["collisions_above_bound"].get<int>() > 0;
  return summary["bound_violations"].get<int>() == 0 && !above ? 0 : 1;
}

int cmd_tune(const std::string& path, int budget, int threads, const std::string& reading, const std::string& json,
             bool progress) {
  if (budget < 0) throw core::InvalidParameter("--budget", budget, "must be >= 1 (0: the scenario's budgets)", "(3.96)");
  if (threads < 1) throw core::InvalidParameter("--threads", threads, "must be >= 1", "training");
  if (!analysis::is_cstr_study(path))
    throw core::InvalidParameter(fmt::format("{}: not a filter study (needs `study: cstr_filters`)", path));
  if (reading != "stated" && reading != "alt")
    throw core::InvalidParameter(fmt::format("--noise-reading '{}': must be stated or alt", reading));
  const auto loaded = analysis::load_cstr_study(path);
  const auto study = reading == "alt" ? analysis::with_alt_reading(loaded) : loaded;
  const auto r = analysis::run_study(study, budget, threads, progress);
  const auto j = analysis::study_json(study, r);
  if (!json.empty()) write_json(j, json);
  if (json == "-") return 0;
  std::cout << "training (J = mean ||x - x^||^2 over the 60 min training run):\n";
  for (const auto& t : j["training"])
    std::cout << fmt::format("  {:>4} {:<5} J {:<12.6g} {:>6} evaluations {:>8.2f} s  {}\n",
                             t["training"].get<std::string>(), t["filter"].get<std::string>(), t["J"].get<double>(),
                             t["evaluations"].get<int>(), t["seconds"].get<double>(), t["parameters"].dump());
  std::cout << "test (c_error (3.115), mean / variance over the realizations):\n";
  for (const auto& t : j["test"])
    std::cout << fmt::format("  u = {:+} K {:>4} {:<5} {:.6g} / {:.3g}\n", t["input"].get<double>(),
                             t["training"].is_null() ? "-" : t["training"].get<std::string>(),
                             t["filter"].get<std::string>(), t["c_error_mean"].get<double>(),
                             t["c_error_var"].get<double>());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"smcverify: constrained sliding mode control, bounds certified and verified"};
  app.require_subcommand(1);
  std::string scenario, json, csv, out_dir = "out/report", shard;
  std::vector<std::string> scenarios;
  analysis::CampaignOptions campaign;
  bool quiet = false, allow_unsafe = false;
  std::optional<double> b_override;   // --b-m
  const char* unsafe_help = "safety scenarios: run although b violates (5.228) (negative control)";
  int report_runs = 32;

  auto* bounds = app.add_subcommand("bounds", "theorem bounds only, no simulation");
  bounds->add_option("scenario", scenario, "scenario YAML")->required();
  bounds->add_option("--json", json, "write JSON to FILE ('-' for stdout)");
  bounds->add_flag("--allow-unsafe", allow_unsafe, unsafe_help);
  const char* b_help = "safety scenarios: stop-zone size b [m] instead of the scenario's safety.b_m";
  bounds->add_option("--b-m", b_override, b_help);

  auto* simulate = app.add_subcommand("simulate", "one run, its trace and its verdicts");
  simulate->add_option("scenario", scenario, "scenario YAML")->required();
  simulate->add_option("--json", json, "write JSON to FILE ('-' for stdout)");
  simulate->add_option("--csv", csv, "write the trace as CSV");
  simulate->add_flag("--allow-unsafe", allow_unsafe, unsafe_help);
  simulate->add_option("--b-m", b_override, b_help);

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
  verify->add_flag("--allow-unsafe", allow_unsafe, unsafe_help);
  verify->add_option("--b-m", b_override, b_help);

  auto* report = app.add_subcommand("report", "bounds, simulations and campaigns as a report");
  report->add_option("scenarios", scenarios, "scenario YAMLs (default: the built-in ones)");
  report->add_option("--out", out_dir, "output directory");
  report->add_option("--runs", report_runs, "campaign runs per scenario");
  report->add_flag("--quiet", quiet, "no progress on stderr");

  int budget = 0, tune_threads = 2;
  std::string reading = "stated";
  auto* tune = app.add_subcommand("tune", "Chapter 3: train EKF, SVSF and the combined filter, then test them");
  tune->add_option("scenario", scenario, "filter study YAML (scenarios/cstr_filters.yaml)")->required();
  tune->add_option("--budget", budget, "evaluations per filter and training model (default: the scenario's)");
  tune->add_option("--threads", tune_threads, "worker threads");
  tune->add_option("--noise-reading", reading, "stated: sigma_CA of (3.104); alt: noise.alt_sigma_CA_mol_l");
  tune->add_option("--json", json, "write JSON to FILE ('-' for stdout)");
  tune->add_flag("--quiet", quiet, "no progress on stderr");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*bounds) return cmd_bounds(scenario, b_override, json, allow_unsafe);
    if (*simulate) return cmd_simulate(scenario, b_override, json, csv, allow_unsafe);
    if (*verify) {
      campaign.progress = !quiet;
      return cmd_verify(scenario, b_override, campaign, json, shard, allow_unsafe);
    }
    if (*tune) return cmd_tune(scenario, budget, tune_threads, reading, json, !quiet);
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
