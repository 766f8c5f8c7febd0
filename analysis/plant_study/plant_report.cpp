#include "analysis/plant_study/plant_report.hpp"

#include <iostream>

#include <fmt/format.h>

#include "analysis/common/section_claims.hpp"
#include "analysis/report/document.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"

namespace smcv::analysis {

using nlohmann::json;

namespace {

json bracket_json(const proofs_check::SupremumBracket& b) {
  return {{"attained", b.attained}, {"argmax", b.argmax}, {"certified", b.certified}, {"boxes", b.boxes}, {"converged", b.converged}};
}

json variables_json(const std::vector<plants::Variable>& vs) {
  json a = json::array();
  for (const auto& v : vs)
    a.push_back({{"name", v.name}, {"unit", v.unit}, {"meaning", v.meaning}, {"lo", v.lo}, {"hi", v.hi}, {"nominal", v.nominal}});
  return a;
}

}  // namespace

json plant_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const SisoChecks& c) {
  json j = siso_bounds_json(s.loop, c);
  j["kind"] = kind;
  j["plant"] = {{"name", m.name}, {"states", variables_json(m.states)}, {"parameters", variables_json(m.parameters)},
                {"output", {{"name", m.output.name}, {"unit", m.output.unit}}},
                {"input", {{"name", m.input.name}, {"unit", m.input.unit}, {"limit", m.input.hi}}}};
  j["reference_w"] = s.w;
  j["start_box"] = s.start;
  j["parameter_box"] = s.parameter_box;
  const auto& b = s.bracket;
  j["bracket"] = {{"abs_psi", bracket_json(b.psi)}, {"gamma", bracket_json(b.gamma_max)}, {"minus_gamma", bracket_json(b.gamma_min)},
                  {"abs_Lg_h", bracket_json(b.lg_h)},
                  {"rule", "attained: a value the plant takes (Ipopt local optimum of seeded samples); certified: interval "
                           "branch-and-bound over the operating box x the parameter box"}};
  return j;
}

std::string plant_bounds_lines(const PlantModel& m, const PlantScenario& s, const SisoChecks& c) {
  const auto& k = s.bracket;
  const std::string y = m.output.unit;
  std::string out = fmt::format(
      "{}: {}, y_r = {} [{}]; on the operating box x the parameter box (certified, attained):\n"
      "  sup |Psi| <= {:.6g} ({:.6g}) {}/s^2, Gamma in [{:.6g}, {:.6g}] (attained [{:.6g}, {:.6g}]), sup |L_g h| <= {:.3g} "
      "(relative degree two), {} + {} + {} + {} boxes\n",
      s.loop.name, m.name, m.output.name, y, k.psi.certified, k.psi.attained, y, -k.gamma_min.certified, k.gamma_max.certified,
      -k.gamma_min.attained, k.gamma_max.attained, k.lg_h.certified + 0.0, k.psi.boxes, k.gamma_min.boxes, k.gamma_max.boxes, k.lg_h.boxes);
  const auto& b = c.bounds;
  out += fmt::format("  er(0) in [{:.6g}, {:.6g}] {}, y_r'(0) in [{:.6g}, {:.6g}] {}/s (enclosure over the start box)\n",
                     s.loop.initial.er_lo, s.loop.initial.er_hi, y, s.loop.initial.ydot_lo, s.loop.initial.ydot_hi, y);
  out += fmt::format("  sigma_r_M {:.6g} {}/s  tau1 {:.4g} s  er_M {:.6g} {}  er_M* {:.6g} {}  tau2 {:.4g} s  tf {:.4g} s  "
                     "|y_r'| <= {:.6g} {}/s after tf; constraint tolerance {:.3g} {}/s ({})\n",
                     b.sigma_r_M.value, y, b.tau1.value, b.er_M.value, y, b.er_M_star.value, y, b.tau2.value, b.tf.value,
                     b.ydot_bound.value, y, c.constraint.value, y, c.constraint.rule);
  const auto er = error_range(m, s.w, s.parameter_box);
  const double u = input_bound(s.loop, c.constraint.value, er[0], er[1], 2000, 200);
  out += fmt::format("  |{}| <= {:.6g} {} a priori (certified on er in [{:.4g}, {:.4g}] {}, |y_r'| <= l(er) + tolerance: every state a run in "
                     "the operating box that keeps the constraint can visit); the input limit {} {} is {}\n", m.input.name, u,
                     m.input.unit, er[0], er[1], y, m.input.hi, m.input.unit,
                     u <= m.input.hi ? "certified" : "checked in every run (the a-priori bound exceeds it)");
  return out;
}

std::string plant_csv(const PlantModel& m, const PlantTrace& t) {
  std::string out = fmt::format("step,t,{0},{0}_dot,{1},sigma_r,l\n", m.output.name, m.input.name);
  for (std::size_t k = 0; k < t.t.size(); ++k)
    out += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", k, t.t[k], t.y[k], t.ydot[k], t.u[k], t.sigma_r[k], t.l[k]);
  return out;
}

namespace {

json figures(const PlantModel& m, const PlantScenario& s, const PlantTrace& tr, const fs::path& dir) {
  json figs = json::object();
  const std::string y = m.output.unit;
  Series up{"+-l(e_r) (5.31)-(5.32)", "l lw 2 lc rgb 'black'", tr.t, tr.l}, down{"", "l lw 2 lc rgb 'black'", tr.t, {}};
  for (double v : tr.l) down.y.push_back(-v);
  Series rate{fmt::format("d{}/dt", m.output.name), "l lw 1.5 lc rgb 'blue'", tr.t, tr.ydot};
  figs["constraint"] = plot(dir, s.loop.name + "_constraint", fmt::format(
      "set title 'Run 0: the constrained rate against its bound'\nset xlabel 't [s]'\nset ylabel '{}/s'\nset key below\nplot {}\n",
      y, series_data(dir, s.loop.name + "_constraint.dat", {up, down, rate})));
  Series out{m.output.name, "l lw 1.5 lc rgb 'blue'", tr.t, tr.y};
  Series ref{"w", "l dt 2 lc rgb 'black'", {tr.t.front(), tr.t.back()}, {s.w, s.w}};
  figs["output"] = plot(dir, s.loop.name + "_output", fmt::format(
      "set title 'Run 0: the output and its set point'\nset xlabel 't [s]'\nset ylabel '{}'\nset key below\nplot {}\n",
      y, series_data(dir, s.loop.name + "_output.dat", {out, ref})));
  Series u{m.input.name, "l lw 1 lc rgb 'dark-green'", tr.t, tr.u};
  figs["input"] = plot(dir, s.loop.name + "_input", fmt::format(
      "set title 'Run 0: the input (Algorithm {})'\nset xlabel 't [s]'\nset ylabel '{}'\nset key below\nplot {}\n",
      s.loop.ideal ? 2 : 3, m.input.unit, series_data(dir, s.loop.name + "_input.dat", {u})));
  return figs;
}

}  // namespace

PlantScenario widened_bound(const PlantScenario& s, double factor) {
  PlantScenario v = s;
  v.loop.name = s.loop.name + "_widened_bound";
  v.loop.bound.a_c *= factor, v.loop.bound.b_c *= factor, v.loop.bound.c_c *= factor;
  return v;
}

json plant_section(const std::string& kind, const PlantModel& m, const PlantScenario& s, const ReportContext& ctx) {
  const SisoChecks c = siso_checks(s.loop);
  core::require_all(c.bounds.hypotheses);
  json sec = plant_bounds_json(kind, m, s, c);
  sec["description"] = s.loop.description;
  if (ctx.progress) std::cerr << fmt::format("report: {} ({} runs, falsification, negative control)\n", s.loop.name, ctx.runs);
  CampaignOptions co;
  co.runs = ctx.runs, co.threads = 2, co.seed = s.loop.seed, co.progress = false;
  sec["campaign"] = run_plant_campaign(m, s, s, c, co);
  std::vector<SectionClaim> claims = campaign_section_claims(sec["campaign"]);
  const SearchOptions so{ctx.runs, s.loop.seed, "esch", false};
  const PlantFalsification f = falsify_plant(m, s, c, so);
  sec["falsification"] = plant_falsification_json(m, s, f);
  claims.push_back(falsification_claim(f.algorithm, "the start box and the parameter box", f.search, f.monte_carlo, s.loop.seed));
  const PlantScenario wide = widened_bound(s, kPlantWidenedBound);
  sec["negative_control"] = {
      {"variant", fmt::format("the controller enforces l(er) x {:g} (a_c, b_c, c_c x {:g}); the plant and the claims (of l) unchanged",
                              kPlantWidenedBound, kPlantWidenedBound)},
      {"campaign", run_plant_campaign(m, s, wide, c, co)}};
  claims.push_back(negative_campaign_claim(sec["negative_control"]["campaign"]));
  sec["claims"] = section_claims_json(claims);
  PlantTrace trace;
  simulate_plant(m, s, c, draw_plant_run(s, s.loop.seed, 0), &trace);
  sec["figures"] = figures(m, s, trace, ctx.fig_dir);
  sec["figures"]["tightness"] = tightness_figure(ctx.fig_dir, s.loop.name + "_tightness", campaign_ratios(sec["campaign"]), 1e-12);
  return sec;
}

void plant_document(const json& sec, Document& doc) {
  const auto& pl = sec["plant"];
  const std::string y = pl["output"]["unit"].get<std::string>();
  const auto& p = sec["parameters"];
  doc.paragraph(fmt::format("{}: y_r = {} [{}] to w = {:g} under Algorithm {}, the input {} held over dt = {:g} s, the plant integrated by RK4, "
                            "{} steps; the bound l(er) = min({:g} er^2 + {:g}, {:g}) {}/s (5.151) on dy_r/dt.",
                            pl["name"].get<std::string>(), pl["output"]["name"].get<std::string>(), y, sec["reference_w"].get<double>(),
                            p["controller"]["algorithm"].get<int>(), pl["input"]["name"].get<std::string>(), p["simulation"]["dt"].get<double>(),
                            p["simulation"]["steps"].get<long long>(), p["constraints"]["a_c"].get<double>(), p["constraints"]["b_c"].get<double>(),
                            p["constraints"]["c_c"].get<double>(), y));
  doc.table({"quantity", "unit", "operating box / uncertainty box", "start box"});
  for (std::size_t i = 0; i < pl["states"].size(); ++i) {
    const auto& v = pl["states"][i];
    doc.row({v["name"].get<std::string>() + " (" + v["meaning"].get<std::string>() + ")", v["unit"].get<std::string>(),
             fmt::format("[{:g}, {:g}]", v["lo"].get<double>(), v["hi"].get<double>()),
             fmt::format("[{:g}, {:g}]", sec["start_box"][i][0].get<double>(), sec["start_box"][i][1].get<double>())});
  }
  for (std::size_t i = 0; i < pl["parameters"].size(); ++i) {
    const auto& v = pl["parameters"][i];
    doc.row({v["name"].get<std::string>() + " (" + v["meaning"].get<std::string>() + ")", v["unit"].get<std::string>(),
             fmt::format("[{:g}, {:g}], nominal {:g}", sec["parameter_box"][i][0].get<double>(), sec["parameter_box"][i][1].get<double>(),
                         v["nominal"].get<double>()), "-"});
  }
  const auto& k = sec["bracket"];
  doc.paragraph(k["rule"].get<std::string>() + ".", "The uncertainty terms of (5.33)-(5.34), by automatic differentiation:");
  doc.table({"quantity", "attained", "certified", "boxes", "within the gap"});
  auto bracket_row = [&](const std::string& what, const json& b, double sign) {
    doc.row({what, fmt_num(sign * b["attained"].get<double>()), fmt_num(sign * b["certified"].get<double>()),
             std::to_string(b["boxes"].get<long long>()), b["converged"].get<bool>() ? "yes" : "no"});
  };
  bracket_row("sup |Psi| = sup |L_f^2 h|", k["abs_psi"], 1);
  bracket_row("inf Gamma = inf L_g L_f h", k["minus_gamma"], -1);
  bracket_row("sup Gamma", k["gamma"], 1);
  bracket_row("sup |L_g h| (0: relative degree two)", k["abs_Lg_h"], 1);
  const auto& b = sec["bounds"];
  doc.table({"bound", "value", "certified enclosure"});
  for (const char* key : {"sigma_r_M", "tau1_s", "er_M", "er_M_star", "tau2_s", "tf_s", "ydot_bound"})
    doc.row({key, fmt_num(b[key]["value"]), fmt::format("[{}, {}]", fmt_num(b[key]["lo"]), fmt_num(b[key]["hi"]))});
  doc.paragraph(fmt::format("{} runs (seed {}), each from a uniform start in the start box with parameters drawn in their box (half of "
                            "them at its vertices).", sec["campaign"]["runs"].get<int>(), sec["campaign"]["seed"].get<unsigned long long>()),
                "Campaign:");
  campaign_worst_table(doc, sec["campaign"]);
  falsification_paragraph(doc, sec["falsification"], "Falsification.");
  const auto& nc = sec["negative_control"];
  doc.paragraph(fmt::format("{}: its campaign must fail its claims ({} of {} runs passed).", nc["variant"].get<std::string>(),
                            nc["campaign"]["runs_passed"].get<int>(), nc["campaign"]["runs"].get<int>()),
                "Negative control (widened bound):");
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
