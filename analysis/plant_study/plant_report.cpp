#include "analysis/plant_study/plant_report.hpp"

#include <iostream>

#include <fmt/format.h>

#include "analysis/common/section_claims.hpp"
#include "analysis/report/document.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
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

void plant_parts(json& j, const std::string& kind, const PlantModel& m, const PlantScenario& s) {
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
}

json plant_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const SisoChecks& c) {
  json j = siso_bounds_json(s.loop, c);
  plant_parts(j, kind, m, s);
  return j;
}

json relay_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const RelayDesign& d) {
  json j = {{"scenario", s.loop.name},
            {"parameters", {{"relay", {{"lambda", d.lambda}, {"mu", d.mu}}}, {"simulation", {{"dt", s.loop.dt}, {"steps", s.loop.steps}}},
                            {"campaign", {{"seed", s.loop.seed}}}}},
            {"hypotheses", hypotheses_json(d.hypotheses)}};
  plant_parts(j, kind, m, s);
  j["relay"] = {{"a_M", bracket_json(d.a_M)}, {"D", bracket_json(d.D)}, {"V", bracket_json(d.V)}, {"k_M", d.k_M}, {"S", d.S},
                {"band", d.band}, {"E", d.E}, {"settle_s", d.settle_s}, {"nominal", d.nominal}};
  return j;
}

std::string relay_bounds_lines(const PlantModel& m, const PlantScenario& s, const RelayDesign& d) {
  const std::string y = m.output.unit;
  return fmt::format(
      "{}: {}, y_r = {} [{}] under the relay (2.89)-(2.91), sigma = e' + {:g} e, mu = {:g}; on the operating box x the parameter box "
      "(certified, attained):\n"
      "  a_M = sup |Psi - Psi~| <= {:.6g} ({:.6g}) (2.85), D = sup |Gamma / Gamma~ - 1| <= {:.6g} ({:.6g}) (2.87), "
      "sup |a~ + lambda y_r'| <= {:.6g} ({:.6g})\n"
      "  k <= {:.6g} (2.96)-(2.97), |sigma'| <= S = {:.6g}; sigma reaches |sigma| <= 2 dt S = {:.4g} {}/s by sqrt2 |sigma(0)| / mu (2.84) "
      "and stays; |e| <= {:.4g} {} from {:.4g} s after reaching (2.77)\n",
      s.loop.name, m.name, m.output.name, y, d.lambda, d.mu, d.a_M.certified, d.a_M.attained, d.D.certified, d.D.attained, d.V.certified,
      d.V.attained, d.k_M, d.S, d.band, y, 2 * d.band / d.lambda, y, d.settle_s + 2 * d.dt);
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
  const bool relay = s.relay.has_value();
  Series up{relay ? "+-2 dt S (2.80), sampled" : "+-l(e_r) (5.31)-(5.32)", "l lw 2 lc rgb 'black'", tr.t, tr.l},
      down{"", "l lw 2 lc rgb 'black'", tr.t, {}};
  for (double v : tr.l) down.y.push_back(-v);
  Series rate{relay ? std::string("sigma = de/dt + lambda e") : fmt::format("d{}/dt", m.output.name), "l lw 1.5 lc rgb 'blue'", tr.t,
              relay ? tr.sigma_r : tr.ydot};
  figs["constraint"] = plot(dir, s.loop.name + "_constraint", fmt::format(
      "set title '{}'\nset xlabel 't [s]'\nset ylabel '{}/s'\nset key below\n{}plot {}\n",
      relay ? "Run 0: the sliding variable against its band" : "Run 0: the constrained rate against its bound", y,
      relay ? "set yrange [-5*" + fmt::format("{:.6g}", tr.l.front()) + ":5*" + fmt::format("{:.6g}", tr.l.front()) + "]\n" : "",
      series_data(dir, s.loop.name + "_constraint.dat", {up, down, rate})));
  Series out{m.output.name, "l lw 1.5 lc rgb 'blue'", tr.t, tr.y};
  Series ref{"w", "l dt 2 lc rgb 'black'", {tr.t.front(), tr.t.back()}, {s.w, s.w}};
  figs["output"] = plot(dir, s.loop.name + "_output", fmt::format(
      "set title 'Run 0: the output and its set point'\nset xlabel 't [s]'\nset ylabel '{}'\nset key below\nplot {}\n",
      y, series_data(dir, s.loop.name + "_output.dat", {out, ref})));
  Series u{m.input.name, "l lw 1 lc rgb 'dark-green'", tr.t, tr.u};
  figs["input"] = plot(dir, s.loop.name + "_input", fmt::format(
      "set title 'Run 0: the input ({})'\nset xlabel 't [s]'\nset ylabel '{}'\nset key below\nplot {}\n",
      relay ? "the relay (2.89)" : s.loop.ideal ? "Algorithm 2" : "Algorithm 3", m.input.unit, series_data(dir, s.loop.name + "_input.dat", {u})));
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
  if (ctx.progress) std::cerr << fmt::format("report: {} ({} runs, falsification, negative control)\n", s.loop.name, ctx.runs);
  CampaignOptions co;
  co.runs = ctx.runs, co.threads = 2, co.seed = s.loop.seed, co.progress = false;
  const SearchOptions so{ctx.runs, s.loop.seed, "esch", false};
  json sec;
  PlantRun run, broken;
  std::string unchecked, variant;
  std::optional<SisoChecks> c;
  std::optional<RelayDesign> d;
  std::optional<PlantScenario> wide;
  if (s.relay) {
    d = relay_design(m, s);
    core::require_all(d->hypotheses);
    sec = relay_bounds_json(kind, m, s, *d);
    run = [&](const PlantSetup& x) { return simulate_relay(m, s, *d, *d, x); };
    const RelayDesign weak = weakened_relay(*d, kRelayWeakening);
    broken = [&m, &s, weak, &d](const PlantSetup& x) { return simulate_relay(m, s, weak, *d, x); };
    variant = fmt::format("the relay's gain designed for {:g} times the uncertainty and rate (a_M, D, mu x {:g}); the plant and the claims "
                          "unchanged", kRelayWeakening, kRelayWeakening);
  } else {
    c = siso_checks(s.loop);
    core::require_all(c->bounds.hypotheses);
    sec = plant_bounds_json(kind, m, s, *c);
    run = [&](const PlantSetup& x) { return simulate_plant(m, s, *c, x); };
    wide = widened_bound(s, kPlantWidenedBound);
    broken = [&](const PlantSetup& x) { return simulate_plant(m, *wide, *c, x); };
    unchecked = short_horizon(s.loop, *c);
    variant = fmt::format("the controller enforces l(er) x {:g} (a_c, b_c, c_c x {:g}); the plant and the claims (of l) unchanged",
                          kPlantWidenedBound, kPlantWidenedBound);
  }
  sec["description"] = s.loop.description;
  sec["campaign"] = run_plant_campaign(s, s.loop.name, run, unchecked, co);
  std::vector<SectionClaim> claims = campaign_section_claims(sec["campaign"]);
  const PlantFalsification f = falsify_plant(s, run, so);
  sec["falsification"] = plant_falsification_json(m, s, f);
  claims.push_back(falsification_claim(f.algorithm, "the start box and the parameter box", f.search, f.monte_carlo, s.loop.seed));
  sec["negative_control"] = {{"variant", variant}, {"campaign", run_plant_campaign(s, s.loop.name + "_broken", broken, unchecked, co)}};
  claims.push_back(negative_campaign_claim(sec["negative_control"]["campaign"]));
  sec["claims"] = section_claims_json(claims);
  PlantTrace trace;
  const PlantSetup first = draw_plant_run(s, s.loop.seed, 0);
  if (d) simulate_relay(m, s, *d, *d, first, &trace);
  else simulate_plant(m, s, *c, first, &trace);
  sec["figures"] = figures(m, s, trace, ctx.fig_dir);
  sec["figures"]["tightness"] = tightness_figure(ctx.fig_dir, s.loop.name + "_tightness", campaign_ratios(sec["campaign"]), 1e-12);
  return sec;
}

void plant_document(const json& sec, Document& doc) {
  const auto& pl = sec["plant"];
  const std::string y = pl["output"]["unit"].get<std::string>();
  const auto& p = sec["parameters"];
  const bool relay = sec.contains("relay");
  if (relay)
    doc.paragraph(fmt::format("{}: y_r = {} [{}] to w = {:g} under the relay (2.89)-(2.91) on sigma = e' + {:g} e (2.77), mu = {:g} (2.82), "
                              "the nominal model at the parameters' nominal values, the input {} held over dt = {:g} s, the plant "
                              "integrated by RK4, {} steps.", pl["name"].get<std::string>(), pl["output"]["name"].get<std::string>(), y,
                              sec["reference_w"].get<double>(), p["relay"]["lambda"].get<double>(), p["relay"]["mu"].get<double>(),
                              pl["input"]["name"].get<std::string>(), p["simulation"]["dt"].get<double>(),
                              p["simulation"]["steps"].get<long long>()));
  else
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
  if (relay) {
    const auto& r = sec["relay"];
    doc.table({"relay bound", "attained", "certified / value", "equation"});
    doc.row({"a_M = sup |Psi - Psi~|", fmt_num(r["a_M"]["attained"]), fmt_num(r["a_M"]["certified"]), "(2.85)"});
    doc.row({"D = sup |Gamma / Gamma~ - 1|", fmt_num(r["D"]["attained"]), fmt_num(r["D"]["certified"]), "(2.87)"});
    doc.row({"sup |a~ + lambda y_r'|", fmt_num(r["V"]["attained"]), fmt_num(r["V"]["certified"]), "(2.96)"});
    doc.row({"k_M (gain at that sup)", "-", fmt_num(r["k_M"]), "(2.96)-(2.97)"});
    doc.row({"band 2 dt S, S = sup |sigma'|", "-", fmt_num(r["band"]), "(2.80), sampled"});
    doc.row({"settling after reaching [s]", "-", fmt_num(r["settle_s"]), "(2.77)"});
  } else {
    const auto& b = sec["bounds"];
    doc.table({"bound", "value", "certified enclosure"});
    for (const char* key : {"sigma_r_M", "tau1_s", "er_M", "er_M_star", "tau2_s", "tf_s", "ydot_bound"})
      doc.row({key, fmt_num(b[key]["value"]), fmt::format("[{}, {}]", fmt_num(b[key]["lo"]), fmt_num(b[key]["hi"]))});
  }
  doc.paragraph(fmt::format("{} runs (seed {}), each from a uniform start in the start box with parameters drawn in their box (half of "
                            "them at its vertices).", sec["campaign"]["runs"].get<int>(), sec["campaign"]["seed"].get<unsigned long long>()),
                "Campaign:");
  campaign_worst_table(doc, sec["campaign"]);
  falsification_paragraph(doc, sec["falsification"], "Falsification.");
  const auto& nc = sec["negative_control"];
  doc.paragraph(fmt::format("{}: its campaign must fail its claims ({} of {} runs passed).", nc["variant"].get<std::string>(),
                            nc["campaign"]["runs_passed"].get<int>(), nc["campaign"]["runs"].get<int>()),
                "Negative control:");
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
