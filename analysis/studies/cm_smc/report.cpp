#include "analysis/studies/cm_smc/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"
#include "analysis/common/study.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/cm_smc/compare.hpp"

namespace smcv::analysis {

namespace {

json figures(const CmSmcScenario& s, const std::vector<CstrControllerRun>& runs, const fs::path& dir) {
  json figs = json::object();
  const fs::path data = dir / (s.name + "_runs.dat");
  {
    std::ostringstream f;
    const auto& t = runs.front().run.t;
    for (std::size_t k = 0; k < t.size(); ++k) {
      f << t[k] << ' ' << runs.front().run.z_ref[k];
      for (const auto& r : runs) f << ' ' << r.run.x1[k] << ' ' << r.run.u[k];
      f << '\n';
    }
    write_text(data, f.str(), "--out");
  }
  const std::string q = fmt::format("'{}'", data.filename().string());
  std::string x1 = fmt::format("{} u 1:2 w l lw 2 lc rgb 'black' dt 2 t 'z_ref'", q), u;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string name = display_name(s.experiment, runs[i].controller);
    x1 += fmt::format(", {} u 1:{} w l lw 1.5 t '{}'", q, 3 + 2 * i, name);
    u += fmt::format("{}{} u 1:{} w l lw 1 t '{}'", i ? ", " : "", q, 4 + 2 * i, name);
  }
  figs["tracking"] = plot(dir, s.name + "_tracking", "set title 'CSTR tracking of (4.94) (like Fig. 4.6a)'\n"
                          "set xlabel 't [min]'\nset ylabel 'C_A [mol/l]'\nset key outside right\nplot " + x1 + "\n");
  figs["inputs"] = plot(dir, s.name + "_inputs", "set title 'Inputs Delta T_c, sampled every T_s (like Fig. 4.6b)'\n"
                        "set xlabel 't [min]'\nset ylabel 'Delta T_c [K]'\nset key outside right\nplot " + u + "\n");
  for (const auto& r : runs)
    if (r.controller == CstrController::kCmSmc) {
      const fs::path w = dir / (s.name + "_weights.dat");
      std::ostringstream f;
      for (std::size_t k = 0; k < r.run.t.size(); ++k)
        f << r.run.t[k] << ' ' << r.run.eta[k] << ' ' << r.run.gain[k] << ' ' << std::abs(r.run.sigma[k]) << '\n';
      write_text(w, f.str(), "--out");
      figs["weights"] = plot(dir, s.name + "_weights", fmt::format(
          "set title 'CM-SMC: eta, the gain k and |sigma| against the layer psi (like Fig. 4.6d)'\n"
          "set xlabel 't [min]'\nset logscale y\nset yrange [1e-4:*]\nset key outside right\n"
          "plot '{0}' u 1:($2 > 0 ? $2 : 1/0) w l lw 1.5 t 'eta', '{0}' u 1:3 w l lw 1.5 t 'k', "
          "'{0}' u 1:($4 > 0 ? $4 : 1/0) w l lw 1 t '|sigma|', {1:g} w l lw 2 lc rgb 'red' dt 2 t 'psi'\n",
          w.filename().string(), s.experiment.cm.psi));
      // Theorem 6: each checked excursion's duration against its bound.
      const fs::path e = dir / (s.name + "_excursions.dat");
      std::ostringstream g;
      for (const auto& ex : r.run.excursions)
        if (ex.certified && !ex.ended_by_step && ex.in_box && ex.duration > 0) g << ex.bound << ' ' << ex.duration << '\n';
      write_text(e, g.str(), "--out");
      figs["excursions"] = plot(dir, s.name + "_excursions",
                                "set title 'Theorem 6: return time of each checked excursion against its bound'\n"
                                "set xlabel 'bound T [controller time unit]'\nset ylabel 't2 - t1'\nset logscale xy\n"
                                "set key top left\nplot '" + e.filename().string() +
                                "' u 1:2 w p pt 7 ps 0.6 t 'excursions', x w l lc rgb 'red' t 't2 - t1 = T'\n");
    }
  return figs;
}

}  // namespace

json cm_smc_section(const std::string& path, bool progress, const fs::path& fig_dir, long long max_steps, int& exit_code) {
  const CmSmcScenario s = load_cm_smc_scenario(path);
  require_steps("timing (training_min + run_min) * 60 / Ts_s * substeps", cm_smc_steps(s), max_steps);
  if (progress) std::cerr << "report: " << s.name << " (" << s.controllers.size() << " controllers, two readings)\n";
  const auto runs = run_cstr_controllers(s.experiment, s.controllers, 2);
  json sec = cm_smc_json(s, path, runs);
  exit_code = std::max(exit_code, cm_smc_exit_code(sec));
  sec["description"] = s.description;
  std::vector<SectionClaim> claims;
  for (const auto& c : sec["controllers"])
    if (c.contains("theorem6"))
      for (auto& k : theorem6_claims(c["name"].get<std::string>(), c["theorem6"])) claims.push_back(std::move(k));
  sec["claims"] = section_claims_json(claims);
  // The literal reading: the printed parameters in the model's own units (mol/l, minutes).
  CmSmcScenario literal = s;
  literal.experiment.concentration_scale = 1;
  literal.experiment.controller_time_unit_s = 60;
  const auto lit = run_cstr_controllers(literal.experiment, literal.controllers, 2);
  json lj = json::array();
  for (const auto& r : lit)
    lj.push_back({{"name", display_name(literal.experiment, r.controller)}, {"mean_e2", r.run.mean_e2},
                  {"mean_u2", r.run.mean_u2}, {"switchings", r.run.switchings_sampled}});
  sec["literal_reading"] = lj;
  sec["figures"] = figures(s, runs, fig_dir);
  Ratios ratios;   // Theorem 6 per controller that it covers: return time and gain peak against their bounds
  for (const auto& c : sec["controllers"])
    if (c.contains("theorem6"))
      for (const auto& [key, what] : {std::pair{"worst_duration_over_bound", "return time"}, std::pair{"worst_gain_over_bound", "gain peak"}})
        if (c["theorem6"][key].is_number())
          ratios.push_back({c["name"].get<std::string>() + ": " + what + " (Theorem 6)", c["theorem6"][key].get<double>()});
  if (!ratios.empty()) sec["figures"]["tightness"] = tightness_figure(fig_dir, s.name, ratios, 1e-12);
  return sec;
}

void cm_smc_document(const json& sec, Document& doc) {
  parameters_table(doc, sec["parameters"], sec["thesis_reference"]);
  const std::string cu = sec["units"]["concentration"], tu = sec["units"]["time"];
  doc.paragraph(fmt::format("Table 4.3 analog, the controllers seeing concentrations in {} and time in {} (the reading "
                            "that explains Table 4.3's scale); int e^2 / Tsim in ({})^2, int u^2 / Tsim in K^2, switchings: sign "
                            "changes of u at the samples (and on the fine grid).", cu, tu, cu));
  doc.table({"controller", "int e^2/T", "thesis", "diff", "int u^2/T", "thesis", "diff", "switchings", "thesis", "fine grid"});
  for (const auto& c : sec["controllers"]) {
    const json& t = c["thesis"];
    auto th = [&](const char* k) -> std::string {
      if (t.is_string()) return t.get<std::string>();
      return t.is_object() && t.contains(k) ? fmt_num(t[k]) : "-";
    };
    auto diff = [&](const char* k) -> std::string {
      const std::string key = std::string(k) + "_difference_percent";
      return t.is_object() && t.contains(key) ? fmt::format("{:+.1f} %", t[key].get<double>()) : "-";
    };
    doc.row({c["name"], fmt_num(c["mean_e2"]), th("int_e2"), diff("int_e2"), fmt_num(c["mean_u2"]), th("int_u2"), diff("int_u2"),
             std::to_string(c["switchings"].get<int>()), th("switchings"), std::to_string(c["switchings_fine"].get<int>())});
  }
  doc.paragraph("The literal reading (mol/l and minutes, the CSTR model's own units, the same printed parameters):");
  doc.table({"controller", "int e^2/T [(mol/l)^2]", "int u^2/T [K^2]", "switchings"});
  for (const auto& c : sec["literal_reading"])
    doc.row({c["name"], fmt_num(c["mean_e2"]), fmt_num(c["mean_u2"]), std::to_string(c["switchings"].get<int>())});
  // How far the literal reading's int e^2 is from the thesis's, in orders of magnitude (CM-SMC's row).
  std::string orders = "-";
  for (std::size_t i = 0; i < sec["controllers"].size(); ++i) {
    const json& c = sec["controllers"][i];
    if (c["name"] == "CM-SMC" && c["thesis"].is_object() && c["thesis"].contains("int_e2"))
      orders = fmt::format("{:.1f}", std::log10(c["thesis"]["int_e2"].get<double>() /
                                                sec["literal_reading"][i]["mean_e2"].get<double>()));
  }
  doc.paragraph(fmt::format("Under the literal reading the same numbers mean other things: lambda = 0.05 per minute is a "
                    "20-minute time constant of the sliding dynamics, and R_cont = 0.001 against errors of hundredths of "
                    "mol/l keeps the predictive input near zero; CM-SMC's int e^2/T is then {} orders of magnitude below "
                    "Table 4.3's. int u^2/T and the switchings depend on the training schedule of (4.95), which the "
                    "thesis does not give: comparable are the scale and the ranking of int e^2 and which controller "
                    "switches least and most, not the digits of u^2 and of the switch counts. Huang's adaptation (the "
                    "same gain law, never reset) measures the reset: compare its int u^2 and switchings with CM-SMC's.",
                    orders));
  const json& th = sec["theorem6"];
  doc.paragraph(fmt::format("Theorem 6 on the operating box x1 in [{}, {}] mol/l, x2 in [{}, {}] K ({} interval cells): m > 0 "
                    "(4.87) {}, rank (4.93) {}; sup |v| <= {} and inf m >= {} (controller units): m_m u_max = {} {} v_M, "
                    "so a return-time bound on the whole box {}. Each excursion is therefore bounded on a box around its "
                    "start (cm_smc_bounds.hpp), whose state the run monitors.",
                    th["box_x1_mol_l"][0].get<double>(), th["box_x1_mol_l"][1].get<double>(),
                    th["box_x2_K"][0].get<double>(), th["box_x2_K"][1].get<double>(), th["cells"].get<int>(),
                    th["m_positive"].get<bool>() ? "certified" : "NOT certified",
                    th["full_rank"].get<bool>() ? "certified" : "NOT certified", fmt_num(th["v_M"]["hi"]),
                    fmt_num(th["m_m"]["lo"]), fmt_num(th["m_m_u_max"]), th["bound_on_the_whole_box"].get<bool>() ? ">" : "<=",
                    th["bound_on_the_whole_box"].get<bool>() ? "exists" : "does not exist with |u| <= u_max"));
  for (const auto& c : sec["controllers"])
    if (c.contains("theorem6")) {
      const json& e = c["theorem6"];
      doc.paragraph(fmt::format("Excursions of the {} run: {} in all, {} checked, {} held, {} violated; not checked: {} left their "
                        "box (assumption violated: they verify nothing), {} had no bound on any box, {} were restarted "
                        "by a reference step. Worst duration / bound: {}. Boxes proven invariant over their bound (no "
                        "monitoring needed): {}.",
                        c["name"].get<std::string>(), e["total"].get<int>(), e["checked"].get<int>(), e["held"].get<int>(),
                        e["violated"].get<int>(), e["left_box"].get<int>(), e["not_certified"].get<int>(),
                        e["ended_by_step"].get<int>(), fmt_num(e["worst_duration_over_bound"]),
                        e["box_proven_invariant"].get<int>()));
    }
  doc.paragraph("The bound: outside the layer sigma' <= v_M - m_m min(k, u_max) with k' >= kappa psi, so sigma(t1 + tau) <= "
        "sigma1 + int_0^tau (v_M - m_m min(k1 + kappa psi s, u_max)) ds; T is the first tau where that falls to psi (a "
        "parabola until the gain reaches u_max, a line of slope m_m u_max - v_M after), with the sampled loop's "
        "corrections: sigma estimated within delta = h/2 sup |x1''|, the gain held over h, the return seen h late.");
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
