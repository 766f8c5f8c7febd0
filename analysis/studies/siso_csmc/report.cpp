#include "analysis/studies/siso_csmc/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/robustness_search.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
#include "analysis/studies/siso_csmc/falsify.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"

namespace smcv::analysis {

std::string write_siso_csv(const SisoScenario& s, const SisoRun& r, const SisoDisturbance& d) {
  std::string out = "step,t,er,ydot,sigma_r,l,psi,gamma\n";
  for (std::size_t k = 0; k < r.er.size(); ++k) {
    const auto step = static_cast<long long>(k);
    out += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", step, static_cast<double>(step) * s.dt, r.er[k],
                       r.ydot[k], r.sigma_r[k], s.bound.value(r.er[k]), d.psi_at(step), d.gamma_at(step));
  }
  return out;
}

std::string reach_lines(const nlohmann::json& r) {
  std::string out = fmt::format("{}: {} for {} of {} steps ({:.4g} s), at most {} boxes, {} sub-boxes mapped, margin l - |y'| >= {:.4g} "
                                "(tolerance {:.3g}), {:.3g} s\n",
                                r["scenario"].get<std::string>(), r["proved"].get<bool>() ? "constraint (5.31)-(5.32) proved" : "NOT proved",
                                r["steps_proved"].get<long long>(), r["steps"].get<long long>(), r["horizon_s"].get<double>(),
                                r["boxes"].get<long long>(), r["box_maps"].get<long long>(), r["lower_bound_margin"].get<double>(),
                                r["tolerance"].get<double>(), r["seconds"].get<double>());
  if (r.contains("failed_box")) {
    const auto& b = r["failed_box"];
    out += fmt::format("  fails at step {}: box er in [{:.6g}, {:.6g}], y' in [{:.6g}, {:.6g}], margin >= {:.4g} only\n",
                       r["failed_step"].get<long long>(), b["er"][0].get<double>(), b["er"][1].get<double>(), b["ydot"][0].get<double>(),
                       b["ydot"][1].get<double>(), r["failed_margin"].get<double>());
    const auto& c = r["counterexample"];
    out += c.is_null() ? (r.contains("model") && r["model"].get<std::string>().starts_with("the plant")
                              ? "  no trajectory of the plant is sought here (falsify searches its runs)\n"
                              : "  no concrete trajectory found that violates it (the enclosure may be too coarse)\n")
                       : fmt::format("  concrete trajectory from er = {:.6g}, y' = {:.6g} ({}) violates it at step {} (margin {:.4g})\n",
                                     c["er0"].get<double>(), c["ydot0"].get<double>(), c["disturbance"].get<std::string>(),
                                     c["step"].get<long long>(), c["margin"].get<double>());
  }
  if (r.contains("model") && r["model"].get<std::string>().starts_with("the plant"))
    out += "  on " + r["model"].get<std::string>() + "\n";
  if (r.contains("assumptions_hold") && !r["assumptions_hold"].get<bool>())
    out += "  the plant's bounds exceed the law's (5.34): the theorems do not cover this run\n";
  return out;
}

namespace {

// The union over every step of the paving, per er column: the lowest and highest y' cell.
struct Envelope {
  std::map<long long, std::pair<long long, long long>> columns;
  void add(const Paving& p) {
    for (const auto& [i, j] : p.cells) {
      auto [it, fresh] = columns.try_emplace(i, j, j);
      if (!fresh) it->second.first = std::min(it->second.first, j), it->second.second = std::max(it->second.second, j);
    }
  }
};

json figures(const SisoScenario& s, const SisoChecks& c, const Envelope& env, const ReachResult& reached, const fs::path& dir) {
  json figs = json::object();
  const std::string env_file = s.name + "_envelope.dat";
  double er_lo = s.initial.er_lo, er_hi = s.initial.er_hi;
  {
    std::ostringstream f;
    for (const auto& [i, js] : env.columns) {
      const double x0 = static_cast<double>(i) * s.cell_er;
      const double lo = static_cast<double>(js.first) * s.cell_ydot, hi = static_cast<double>(js.second + 1) * s.cell_ydot;
      f << fmt::format("{:.6g} {:.6g} {:.6g}\n{:.6g} {:.6g} {:.6g}\n", x0, lo, hi, x0 + s.cell_er, lo, hi);
      er_lo = std::min(er_lo, x0), er_hi = std::max(er_hi, x0 + s.cell_er);
    }
    write_text(dir / env_file, f.str(), "--out");
  }
  std::vector<Series> series;
  Series upper{"+-l(er) (5.31)-(5.32)", "l lw 2 lc rgb 'black'", {}, {}}, lower{"", "l lw 2 lc rgb 'black'", {}, {}};
  for (int k = 0; k <= 400; ++k) {
    const double e = er_lo + (er_hi - er_lo) * k / 400;
    upper.x.push_back(e), upper.y.push_back(s.bound.value(e));
    lower.x.push_back(e), lower.y.push_back(-s.bound.value(e));
  }
  series.push_back(upper), series.push_back(lower);
  Series runs_margin{"sampled runs (least margin per step)", "l lw 1.5 lc rgb 'dark-green'", {}, {}};
  // The sampled runs over the proved horizon only: beyond it the enclosure says nothing.
  const auto horizon = static_cast<std::size_t>(reached.steps_proved + 1);
  std::vector<double> least(horizon, 1e300);
  for (int k = 0; k < 8; ++k) {
    const SisoSetup x = draw_siso_run(s, s.seed, k);
    SisoRun r = simulate_siso(s, c, x.start, x.disturbance, true);
    r.er.resize(std::min(horizon, r.er.size())), r.ydot.resize(r.er.size());
    for (std::size_t t = 0; t < r.er.size(); ++t) least[t] = std::min(least[t], s.bound.value(r.er[t]) - std::abs(r.ydot[t]));
    series.push_back({k == 0 ? "sampled runs (to the proved horizon)" : "", "l lw 1 lc rgb 'dark-green'", std::move(r.er), std::move(r.ydot)});
  }
  const std::string curves = series_data(dir, s.name + "_enclosure.dat", series);
  figs["enclosure"] = plot(dir, s.name + "_enclosure", fmt::format(
      "set title 'Reachable states of every step (grid enclosure) against sampled runs and the constraint'\n"
      "set xlabel 'e_r'\nset ylabel 'dy_r/dt'\nset key below\n"
      "plot '{}' u 1:2:3 w filledcurves lc rgb '#9db9e0' fs solid 0.6 t 'enclosure of every admissible Psi, Gamma', {}\n",
      env_file, curves));
  Series proof{"certified lower bound (reach)", "l lw 1.5 lc rgb 'blue'", {}, reached.step_margins};
  for (std::size_t t = 0; t < reached.step_margins.size(); ++t) proof.x.push_back(static_cast<double>(t) * s.dt);
  for (std::size_t t = 0; t < least.size(); ++t) runs_margin.x.push_back(static_cast<double>(t) * s.dt), runs_margin.y.push_back(least[t]);
  Series floor{"-tolerance", "l dt 2 lc rgb 'red'", {0.0, static_cast<double>(reached.steps_proved) * s.dt}, {-c.constraint.value, -c.constraint.value}};
  figs["margin"] = plot(dir, s.name + "_margin", fmt::format(
      "set title 'Constraint margin l(e_r) - |dy_r/dt| per step: proved lower bound and sampled runs'\n"
      "set xlabel 't'\nset ylabel 'margin'\nset key below\nplot {}\n",
      series_data(dir, s.name + "_margin.dat", {proof, runs_margin, floor})));
  return figs;
}

}  // namespace

json siso_section(const SisoScenario& s, const ReportContext& ctx) {
  const SisoChecks c = siso_checks(s);
  core::require_all(c.bounds.hypotheses);
  json sec = siso_bounds_json(s, c);
  sec["description"] = s.description;
  if (ctx.progress) std::cerr << fmt::format("report: {} ({} runs, falsification, reachability, negative control)\n", s.name, ctx.runs);
  CampaignOptions co;
  co.runs = ctx.runs, co.threads = 2, co.seed = s.seed, co.progress = false;
  sec["campaign"] = run_siso_campaign(s, c, co);
  std::vector<SectionClaim> claims = campaign_section_claims(sec["campaign"]);
  const SearchOptions so{ctx.runs, s.seed, "esch", false};
  const std::string box = "the initial box under piecewise-constant Psi, Gamma (5.34)";
  const SisoFalsification f = falsify_siso(c, s, so);
  sec["falsification"] = siso_falsification_json(s, f);
  claims.push_back(falsification_claim(f.algorithm, box, f.search, f.monte_carlo, s.seed));
  Envelope env;
  const ReachResult r = reach(s, c.constraint, {s.reach_steps, 2, false, [&](long long, const Paving& p) { env.add(p); }});
  sec["reachability"] = reach_json(s, r);
  claims.push_back(reach_claim(r));
  const SisoScenario weak = undersized_gain(s, kUndersizedGain);
  const SisoFalsification wf = falsify_siso(c, weak, so);
  const ReachResult wr = reach(weak, c.constraint, {s.reach_steps, 2, false, nullptr});
  sec["negative_control"] = {{"variant", fmt::format("the controller's gains divided by {:g} (its Gamma_m, Gamma_M x {:g}); the plant and the claims unchanged", kUndersizedGain, kUndersizedGain)},
                             {"falsification", siso_falsification_json(weak, wf)},
                             {"reachability", reach_json(weak, wr)}};
  for (SectionClaim n : {falsification_claim(wf.algorithm, box, wf.search, wf.monte_carlo, s.seed), reach_claim(wr)}) {
    n.negative_control = true;
    claims.push_back(std::move(n));
  }
  sec["claims"] = section_claims_json(claims);
  sec["figures"] = figures(s, c, env, r, ctx.fig_dir);
  sec["figures"]["tightness"] = tightness_figure(ctx.fig_dir, s.name + "_tightness", campaign_ratios(sec["campaign"]), 1e-12);
  return sec;
}

void siso_document(const json& sec, Document& doc) {
  const auto& p = sec["parameters"];
  const auto& b = sec["bounds"];
  doc.paragraph(fmt::format(
      "y'' = Psi + Gamma u (5.33) with |Psi| <= {:g}, Gamma in [{:g}, {:g}] (5.34) under Algorithm {}, Euler at dt = {:g} for {} steps; "
      "constraint bound l(er) = min({:g} er^2 + {:g}, {:g}) (5.151); initial box er in [{:g}, {:g}], y' in [{:g}, {:g}].",
      p["plant"]["Psi_M"].get<double>(), p["plant"]["Gamma_m"].get<double>(), p["plant"]["Gamma_M"].get<double>(),
      p["controller"]["algorithm"].get<int>(), p["simulation"]["dt"].get<double>(), p["simulation"]["steps"].get<long long>(),
      p["constraints"]["a_c"].get<double>(), p["constraints"]["b_c"].get<double>(), p["constraints"]["c_c"].get<double>(),
      p["initial"]["er"][0].get<double>(), p["initial"]["er"][1].get<double>(), p["initial"]["ydot"][0].get<double>(),
      p["initial"]["ydot"][1].get<double>()));
  doc.table({"bound", "value", "certified enclosure"});
  for (const char* key : {"sigma_r_M", "tau1_s", "er_M", "er_M_star", "tau2_s", "tf_s", "ydot_bound"})
    doc.row({key, fmt_num(b[key]["value"]), fmt::format("[{}, {}]", fmt_num(b[key]["lo"]), fmt_num(b[key]["hi"]))});
  doc.paragraph(fmt::format("{} runs (seed {}), each from a uniform start in the box under piecewise-constant Psi, Gamma held {} steps "
                            "(half of them at the bounds).", sec["campaign"]["runs"].get<int>(), sec["campaign"]["seed"].get<unsigned long long>(),
                            p["simulation"]["hold_steps"].get<int>()), "Campaign:");
  campaign_worst_table(doc, sec["campaign"]);
  auto reachability = [&](const json& r) {
    std::string text = fmt::format("{} for {} of {} steps: every state reachable under every admissible Psi_k, Gamma_k is enclosed by at most "
                                   "{} grid cells of {:g} x {:g} ({} sub-boxes mapped, {:.3g} s); certified margin l(er) - |y'| >= {:.4g} "
                                   "(tolerance {:.3g}).", r["proved"].get<bool>() ? "The constraint (5.31)-(5.32) is proved" : "The proof fails",
                                   r["steps_proved"].get<long long>(), r["steps"].get<long long>(), r["boxes"].get<long long>(),
                                   p["reach"]["cell_er"].get<double>(), p["reach"]["cell_ydot"].get<double>(), r["box_maps"].get<long long>(),
                                   r["seconds"].get<double>(), r["lower_bound_margin"].get<double>(), r["tolerance"].get<double>());
    if (r.contains("failed_box")) {
      const auto& fb = r["failed_box"];
      text += fmt::format(" It fails at step {} in the box er in [{:.5g}, {:.5g}], y' in [{:.5g}, {:.5g}] (margin >= {:.4g} only).",
                          r["failed_step"].get<long long>(), fb["er"][0].get<double>(), fb["er"][1].get<double>(), fb["ydot"][0].get<double>(),
                          fb["ydot"][1].get<double>(), r["failed_margin"].get<double>());
      const auto& ce = r["counterexample"];
      text += ce.is_null() ? " No concrete trajectory found that violates it."
                           : fmt::format(" A concrete trajectory from er = {:.5g}, y' = {:.5g} ({}) exceeds the bound at step {}.", ce["er0"].get<double>(),
                                         ce["ydot0"].get<double>(), ce["disturbance"].get<std::string>(), ce["step"].get<long long>());
    }
    doc.paragraph(text, "Reachability:");
  };
  falsification_paragraph(doc, sec["falsification"], "Falsification.");
  reachability(sec["reachability"]);
  const auto& nc = sec["negative_control"];
  doc.paragraph(fmt::format("{}: both must find the violation.", nc["variant"].get<std::string>()), "Negative control (undersized gain):");
  falsification_paragraph(doc, nc["falsification"], "Falsification of the variant.");
  reachability(nc["reachability"]);
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
