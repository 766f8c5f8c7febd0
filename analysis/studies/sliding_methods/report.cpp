#include "analysis/studies/sliding_methods/report.hpp"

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
#include "analysis/studies/sliding_methods/scenario.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

// The explicit/implicit comparison and its figure: chattering amplitude against dt, log-log.
nlohmann::json discretization_section(const SlidingMethodsScenario& s, const std::filesystem::path& dir, nlohmann::json& figs) {
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::vector<std::pair<double, double>>> by_curve;
  for (const auto& r : compare_discretizations(s.super_twisting)) rows.push_back(to_json(r));
  for (const auto& r : rows)
    by_curve[r["law"].get<std::string>() + ", " + r["discretization"].get<std::string>()].push_back(
        {r["dt"].get<double>(), r["amplitude"].get<double>()});
  const std::string cmd = curves_data(dir, s.name + "_discretization.dat", Curves(by_curve.begin(), by_curve.end()), 1e-16, "lp lw 1.5");
  figs["discretization"] = plot(dir, s.name + "_discretization",
                                "set title 'Chattering amplitude (half the largest sample-to-sample jump of sigma_1)'\nset key below\n"
                                "set xlabel 'dt [s]'\nset ylabel 'amplitude'\nset logscale xy\nplot " + cmd + "\n");
  return rows;
}

}  // namespace

nlohmann::json sliding_methods_json(const SlidingMethodsScenario& s, unsigned long long seed, int runs) {
  nlohmann::json checks = nlohmann::json::array();
  std::vector<MethodCheck> all{check_unit_vector(seed, runs, 1.0, s.linear)};
  for (auto& c : check_integral_tracking(seed, runs, 1.0, false, s.linear)) all.push_back(std::move(c));
  for (auto& c : check_output_feedback(seed, runs, false, s.linear)) all.push_back(std::move(c));
  for (int l = 0; l <= 1; ++l)   // (2.128) for r = 1 ... 4, (2.131) with l = 1 for r = 2 ... 4
    for (int r = 1 + l; r <= 4; ++r) all.push_back(check_arbitrary_order(seed, runs, r, l, false, s.arbitrary_order));
  for (const auto& c : {check_boundary_layer(seed, runs, 1.0, s.linear), check_integral_smc(seed, runs, 1.0, s.linear),
                        check_unmatched(seed, runs, false, s.linear),
                        check_non_affine(seed, runs, 1.0),
                        check_mimo_relay(seed, runs, false, s.relay_dt), check_fast_terminal(seed, runs, false, s.terminal),
                        check_robot_fast_terminal(seed, runs, false, s.robot_fast_terminal),
                        check_edwards_shtessel(seed, runs, 1.0, s.edwards_shtessel),
                        check_super_twisting(seed, runs, s.super_twisting, 1.0)})
    all.push_back(c);
  for (int r = 3; r <= s.terminal.chain_max_order; ++r) all.push_back(check_terminal_chain(seed, runs, 1.0, s.terminal, r));
  for (auto& c : check_multi_input_cm_smc(seed, runs, false, s.multi_input_cm_smc)) all.push_back(std::move(c));
  for (const auto& c : all) checks.push_back(to_json(c));
  bool passed = true;
  for (const auto& c : checks) passed &= c["violations"].get<int>() == 0 && c["runs"].get<int>() > 0;
  return {{"kind", "sliding_methods"}, {"scenario", s.name}, {"seed", seed}, {"runs_per_method", runs},
          {"checks", checks}, {"passed", passed}};
}

void sliding_methods_document(const nlohmann::json& sec, Document& doc) {
  doc.paragraph(fmt::format("Seed {}, {} seeded runs per method on random test systems (n = 4, m = 2 for the linear "
                            "methods; 2-3 coupled channels for the relay; double and triple integrators for the "
                            "terminal manifolds, and Chapter 5's two-link robot under computed torque as a named "
                            "example; first-order sliding variables for super-twisting and Edwards-Shtessel). Worst / "
                            "bound <= 1 means the claim held in every run; runs whose assumptions failed are not "
                            "counted (see the notes).",
                            sec["seed"].get<unsigned long long>(), sec["runs_per_method"].get<int>()));
  checks_table(doc, sec["checks"], "method");
  doc.paragraph("Each check's tests also run a broken variant that must exceed the bound (tests/test_linear_smc.cpp, "
                "test_mimo_relay.cpp, test_fast_terminal.cpp, test_edwards_shtessel.cpp, test_super_twisting.cpp). Incremona et al.'s constrained SMC has its own "
                "section (Section 5.1.1); Section 2.2's observers and Levant's differentiator have theirs.");
  doc.heading(3, "Explicit against implicit discretization (beyond the thesis)");
  doc.paragraph("Each law on one fixed plant with a smooth matched disturbance, sampled with a zero-order hold at dt (20 plant "
                "sub-steps per sample), the last 2 s of 6 s. Amplitude: half the largest jump of the sampled sigma_1 between "
                "samples; sign changes of sigma_1 per second; accuracy sup ||sigma||. The implicit law solves the one-step "
                "inclusion of its nominal sliding dynamics (Acary and Brogliato 2010); the explicit one is the thesis's form "
                "and stays the default.");
  doc.table({"law", "discretization", "dt [s]", "amplitude", "sign changes / s", "sup |sigma|"});
  for (const auto& r : sec["discretization"])
    doc.row({r["law"], r["discretization"], fmt::format("{:g}", r["dt"].get<double>()), fmt_num(r["amplitude"]),
             fmt::format("{:g}", r["sign_changes_per_s"].get<double>()), fmt_num(r["sup_sigma"])});
  // The accuracy each discretization buys, computed: implicit over explicit sup ||sigma|| at the largest dt.
  std::map<std::string, std::map<std::string, double>> at_largest;
  double largest = 0;
  for (const auto& r : sec["discretization"]) largest = std::max(largest, r["dt"].get<double>());
  for (const auto& r : sec["discretization"])
    if (r["dt"].get<double>() == largest) at_largest[r["law"]][r["discretization"]] = r["sup_sigma"].get<double>();
  std::string ratio = fmt::format("At dt = {:g} s, sup ||sigma|| implicit / explicit:", largest);
  for (const auto& [law, v] : at_largest) ratio += fmt::format(" {} {:.3g};", law, v.at("implicit") / v.at("explicit"));
  doc.paragraph(ratio + " above one means the implicit law, whose one-step prediction omits the disturbance, settles at an "
                "offset of order dt |Psi| that the explicit super-twisting (accuracy of order dt^2) does not have.");
  doc.figures(sec["scenario"]);
}

nlohmann::json sliding_methods_section(const std::string& path, const ReportContext& c) {
  const auto sc = load_sliding_methods_scenario(path);
  if (c.progress) std::cerr << "report: " << sc.name << " (" << std::max(1, std::min(c.runs, sc.runs)) << " runs per method)\n";
  auto sec = sliding_methods_json(sc, sc.seed, std::max(1, std::min(c.runs, sc.runs)));
  sec["description"] = sc.description;
  nlohmann::json figs = nlohmann::json::object();
  figs["tightness"] = tightness_figure(c.fig_dir, sc.name, check_ratios(sec["checks"]), 1e-12);
  sec["discretization"] = discretization_section(sc, c.fig_dir, figs);
  sec["figures"] = figs;
  sec["claims"] = section_claims_json(checks_section_claims(sec["checks"], sc.seed));
  return sec;
}

}  // namespace smcv::analysis
