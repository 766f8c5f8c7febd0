#include "analysis/studies/sliding_observers/report.hpp"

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
#include "analysis/studies/sliding_observers/input_affine_check.hpp"
#include "analysis/studies/sliding_observers/named_examples.hpp"
#include "analysis/studies/sliding_observers/observer_checks.hpp"
#include "analysis/studies/sliding_observers/scenario.hpp"

namespace smcv::analysis {

namespace {

nlohmann::json exponent_json(const std::vector<ExponentRow>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : rows)
    a.push_back({{"order", r.order}, {"derivative", r.derivative}, {"theory_tau", r.theory_tau}, {"measured_tau", r.measured_tau},
                 {"theory_noise", r.theory_noise}, {"measured_noise", r.measured_noise},
                 {"euler_tau", r.euler_tau}, {"euler_noise", r.euler_noise}});
  return a;
}

std::string errors_figure(const std::vector<ErrorTrace>& traces, const std::string& name, const std::filesystem::path& dir) {
  Curves curves;
  for (const auto& tr : traces) {
    curves.push_back({tr.observer, {}});
    for (std::size_t k = 0; k < tr.t.size(); ++k) curves.back().second.push_back({tr.t[k], tr.error[k]});
  }
  const std::string cmd = curves_data(dir, name + "_errors.dat", curves, 1e-14, "l lw 1.5");
  return plot(dir, name + "_errors", "set title 'Estimation errors of the named examples'\nset key below\nset logscale y\nset format y '10^{%L}'\n"
                                     "set xlabel 't [s]'\nset ylabel 'error'\nplot " + cmd + "\n");
}

nlohmann::json discretization_section(const SlidingObserversScenario& s, const std::filesystem::path& dir, nlohmann::json& figs) {
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::vector<std::pair<double, double>>> curves;
  for (const auto& r : compare_differentiator_discretizations(s.differentiator, s.seed)) {
    nlohmann::json err = nlohmann::json::array();
    for (int i = 0; i <= r.order; ++i) err.push_back(r.error[static_cast<std::size_t>(i)]);
    rows.push_back({{"order", r.order}, {"discretization", r.discretization}, {"tau", r.tau}, {"error", err}, {"chattering", r.chattering}});
    curves[fmt::format("n = {}, {}", r.order, r.discretization)].push_back({r.tau, r.error[1]});
  }
  const std::string cmd = curves_data(dir, s.name + "_differentiator_discretization.dat", Curves(curves.begin(), curves.end()),
                                      1e-16, "lp lw 1.5");
  figs["differentiator_discretization"] = plot(dir, s.name + "_differentiator_discretization",
                                               "set title 'Differentiator accuracy against tau: explicit and implicit'\nset key below\n"
                                               "set xlabel 'tau [s]'\nset ylabel 'sup |z_1 - f_dot|'\nset logscale xy\nplot " + cmd + "\n");
  return rows;
}

}  // namespace

nlohmann::json sliding_observers_json(const SlidingObserversScenario& s, unsigned long long seed, int runs, bool progress) {
  std::vector<MethodCheck> all;
  auto listed = [&](const char* name) { return std::find(s.observers.begin(), s.observers.end(), name) != s.observers.end(); };
  if (listed("utkin")) {
    all = check_utkin(s.system, seed, runs, 1.0);
    if (progress) std::cerr << "sliding_observers: Utkin done\n";
  }
  if (listed("walcott_zak")) {
    all.push_back(check_walcott_zak(s.system, seed, runs, 1.0, false, s.designs));
    if (progress) std::cerr << "sliding_observers: Walcott-Zak done\n";
  }
  if (listed("edwards_spurgeon")) {
    all.push_back(check_edwards_spurgeon(s.system, seed, runs, 1.0, s.designs));
    all.push_back(check_fault_reconstruction(s.system, seed, runs, 1.0));
    if (progress) std::cerr << "sliding_observers: Edwards-Spurgeon done\n";
  }
  all.push_back(check_barbot(seed, runs, 1.0));
  all.push_back(check_companion_observer(seed, runs, 1.0));   // (2.181)-(2.188)
  all.push_back(check_input_affine_observer(seed, runs, InputAffineVariant::faithful));   // (2.189)-(2.193)
  if (progress) std::cerr << "sliding_observers: Barbot done\n";
  const auto rows = measure_exponents(s.differentiator, seed);
  for (auto& c : check_exponents(rows, s.exponent_tolerance)) all.push_back(std::move(c));
  if (progress) std::cerr << "sliding_observers: differentiator exponents done\n";
  nlohmann::json checks = nlohmann::json::array();
  bool passed = true;
  for (const auto& c : all) {
    checks.push_back(to_json(c));
    passed &= c.violations == 0 && c.runs > 0;
  }
  return {{"kind", "sliding_observers"}, {"scenario", s.name}, {"seed", seed}, {"runs_per_observer", runs},
          {"checks", checks}, {"exponents", exponent_json(rows)}, {"passed", passed}};
}

void sliding_observers_document(const nlohmann::json& sec, Document& doc) {
  doc.paragraph(fmt::format(
      "Seed {}, {} seeded runs per observer on random test systems (n = 4, p = 2, one input or fault for the linear "
      "observers; n = 3 triangular systems for Barbot's), run 0 of each being a named example (the DC motor, the Van der "
      "Pol oscillator). Plant and observer advance by explicit Euler at the same dt, so every band below is computed "
      "before the run from dt and the gains (observer_checks.hpp). Worst / bound <= 1 means the claim held in every run.",
      sec["seed"].get<unsigned long long>(), sec["runs_per_observer"].get<int>()));
  checks_table(doc, sec["checks"], "observer");
  doc.paragraph("What the thesis leaves open and how the suite reads it: (2.166) and (2.178) are written A P + P A^T = -Q; the "
                "Lyapunov arguments need A^T P + P A = -Q (solved; for the diagonal A_s22 both agree). (2.179)'s rho >= xi_M + eta "
                "omits the A_bar21 e1 term of the reaching condition: the note shows how much larger the sufficient rho is. "
                "(2.203)-(2.205) omit Barbot's equivalent-value operator, without which every stage switches with the first; it is "
                "a first-order filter here. The differentiator's parameters are Levant (2003)'s 1.1, 1.5, 2, 3, 5, 8. (2.189)-(2.193) end at "
                "\"all transformed states can be estimated\": the suite gives the plant's own states back as Phi^-1(z) (Newton with the "
                "Jacobian (2.197)), and the differentiator's L (2.184) is certified over the box, so it is larger than any run needs.");
  doc.heading(3, "Levant's differentiator: accuracy exponents");
  doc.paragraph("Recursive form (2.185)-(2.188); fitted slopes of log sup|z_i - f^(i)| (second half of each run) against log tau "
                "without noise and against log eps at the noise runs' tau. Levant (2003)'s exponents hold for the explicit step "
                "with Livne and Levant (2014)'s Taylor terms (the claim checked above); the thesis's equations stepped by plain "
                "Euler are shown beside it: their error is O(tau) in every z_i, which also hides the noise exponent at small eps.");
  doc.table({"n", "i", "tau: theory", "tau: Taylor terms", "tau: plain Euler", "eps: theory", "eps: Taylor terms", "eps: plain Euler"});
  for (const auto& r : sec["exponents"])
    doc.row({std::to_string(r["order"].get<int>()), std::to_string(r["derivative"].get<int>()),
             fmt::format("{:g}", r["theory_tau"].get<double>()), fmt::format("{:.2f}", r["measured_tau"].get<double>()),
             fmt::format("{:.2f}", r["euler_tau"].get<double>()), fmt::format("{:.3f}", r["theory_noise"].get<double>()),
             fmt::format("{:.3f}", r["measured_noise"].get<double>()), fmt::format("{:.3f}", r["euler_noise"].get<double>())});
  doc.heading(3, "The differentiator's implicit discretization (beyond the thesis)");
  doc.paragraph("Non-recursive form, the one-step inclusion solved exactly (levant_differentiator.hpp). Chattering: mean "
                "|z_n(k+1) - z_n(k) - tau f^(n+1)| per step over tau L.");
  doc.table({"n", "discretization", "tau [s]", "sup |z_0 - f|", "sup |z_1 - f'|", "sup |z_n - f^(n)|", "chattering"});
  for (const auto& r : sec["discretization"]) {
    const auto& e = r["error"];
    doc.row({std::to_string(r["order"].get<int>()), r["discretization"], fmt::format("{:g}", r["tau"].get<double>()),
             fmt_num(e[0]), fmt_num(e[1]), fmt_num(e[e.size() - 1]), fmt::format("{:.3g}", r["chattering"].get<double>())});
  }
  doc.figures(sec["scenario"]);
}

nlohmann::json sliding_observers_section(const std::string& path, const ReportContext& c) {
  const auto sc = load_sliding_observers_scenario(path, c.max_steps);
  const int runs = std::max(1, std::min(c.runs, sc.runs));
  if (c.progress) std::cerr << "report: " << sc.name << " (" << runs << " runs per observer)\n";
  auto sec = sliding_observers_json(sc, sc.seed, runs, c.progress);
  sec["description"] = sc.description;
  nlohmann::json figs = nlohmann::json::object();
  figs["tightness"] = tightness_figure(c.fig_dir, sc.name, check_ratios(sec["checks"]), 1e-12);
  figs["errors"] = errors_figure(named_example_traces(sc.system, sc.observers, sc.designs, 10, 200), sc.name, c.fig_dir);
  sec["discretization"] = discretization_section(sc, c.fig_dir, figs);
  sec["figures"] = figs;
  sec["claims"] = section_claims_json(checks_section_claims(sec["checks"], sc.seed));
  return sec;
}

}  // namespace smcv::analysis
