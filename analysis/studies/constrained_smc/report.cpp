#include "analysis/studies/constrained_smc/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/robustness_search.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/falsify.hpp"
#include "analysis/studies/constrained_smc/results_json.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::analysis {

namespace {

// A bound that holds from `from(k, j)` seconds after the start of each move k to its end, at
// `value(k, j)`: one series per move, titled once.
template <class From, class Value>
void bound_per_move(const ScenarioBounds& b, const RunResult& r, int j, const std::string& title, const std::string& style,
                    From from, Value value, std::vector<Series>& out) {
  for (std::size_t k = 0; k < b.segments.size() && k < r.segments.size(); ++k) {
    const double a = r.segments[k].start_s + from(k, j), z = r.segments[k].end_s;
    if (z > a) out.push_back({k == 0 ? title : "", style, {a, z}, {value(k, j), value(k, j)}});
  }
}

// A time plot on a log axis (values below `floor` drawn at it).
std::string log_time_plot(const fs::path& dir, const std::string& stem, const std::string& title, const std::string& ylabel,
                          const std::vector<Series>& series, double floor) {
  return plot(dir, stem, fmt::format("set title '{}'\nset xlabel 't [s]'\nset ylabel '{}'\nset logscale y\nset format y '10^{{%L}}'\n"
                                     "set key below\nplot {}\n", title, ylabel, series_data(dir, stem + ".dat", series, floor)));
}

json figures_for(const Scenario& s, const ScenarioBounds& b, const RunResult& r, const fs::path& dir) {
  const auto& tr = r.trace;
  auto column = [&](auto f) {
    Series c;
    for (const auto& x : tr) c.x.push_back(x.t), c.y.push_back(f(x));
    return c;
  };
  auto with = [](Series c, std::string title, std::string style) {
    c.title = std::move(title);
    c.style = std::move(style);
    return c;
  };
  auto joint = [&](std::size_t k, int j) -> const proofs_check::JointBounds& { return b.segments[k].joints[j]; };
  json figs = json::object();
  for (int j = 0; j < 2; ++j) {
    const std::string J = std::to_string(j + 1), stem = fmt::format("{}_joint{}", s.name, J);
    // |e_r| against er_M* at t0 + tau1 (5.124)/(5.126), (5.130) and er_M after tf (5.118), log axis.
    std::vector<Series> err{with(column([&](const TraceSample& x) { return std::abs(x.w(j) - x.q(j)); }), "|e_r," + J + "|", "l lw 1.5 lc rgb '#1f77b4'")};
    bound_per_move(b, r, j, "er_M* (5.126), from t0 + tau1", "l dt 2 lw 2 lc rgb '#ff7f0e'",
                   [&](std::size_t k, int jj) { return joint(k, jj).tau1.hi; },
                   [&](std::size_t k, int jj) { return joint(k, jj).er_M_star.hi; }, err);
    bound_per_move(b, r, j, "er_M (5.119), from tf", "l lw 2 lc rgb '#d62728'",
                   [&](std::size_t k, int jj) { return joint(k, jj).tf.hi; },
                   [&](std::size_t k, int jj) { return joint(k, jj).er_M.hi; }, err);
    figs["joint" + J + "_error"] = log_time_plot(
        dir, stem + "_error", "Joint " + J + " tracking error against its guaranteed bounds (Theorem 14; Figs. 5.6-5.7 show it on the angle)",
        "|e_r| [rad]", err, 1e-12);
    // |q'| against the constraint l_c (5.151) and (5.127) after tf.
    std::vector<Series> vel{with(column([&](const TraceSample& x) { return std::abs(x.qd(j)); }), "|dq" + J + "/dt|", "l lw 1.5 lc rgb '#1f77b4'"),
                            with(column([&](const TraceSample& x) { return x.l(j); }), "constraint l_c (5.151)", "l lw 2 lc rgb '#d62728'")};
    bound_per_move(b, r, j, "(5.127) after tf", "l dt 2 lw 2 lc rgb '#2ca02c'",
                   [&](std::size_t k, int jj) { return joint(k, jj).tf.hi; },
                   [&](std::size_t k, int jj) { return joint(k, jj).ydot_bound.hi; }, vel);
    figs["joint" + J + "_velocity"] = log_time_plot(
        dir, stem + "_velocity", "Joint " + J + " speed against the constraint (5.151) and the bound (5.127)", "|dq/dt| [rad/s]", vel, 1e-12);
    // sigma_r against the reaching bound sigma_r,M - rho t (5.94) and its domain eps_r + eps_c,M (5.95).
    std::vector<Series> sig{with(column([&](const TraceSample& x) { return std::abs(x.sigma_r(j)); }), "|sigma_r," + J + "|", "l lw 1.5 lc rgb '#1f77b4'")};
    for (std::size_t k = 0; k < b.segments.size() && k < r.segments.size(); ++k) {
      const auto& jb = joint(k, j);
      const double t0 = r.segments[k].start_s, z = std::min(t0 + jb.tau1.hi, r.segments[k].end_s);
      Series reach{k == 0 ? "sigma_r,M - rho (t - t0) (5.94)" : "", "l dt 2 lw 2 lc rgb '#ff7f0e'", {}, {}};
      for (int i = 0; i <= 64; ++i) {   // linear in t: sampled, since the axis is logarithmic
        const double ti = t0 + (z - t0) * i / 64;
        reach.x.push_back(ti);
        reach.y.push_back(std::max(jb.sigma_r_M.hi - jb.rho.lo * (ti - t0), jb.sigma_r_domain));
      }
      sig.push_back(std::move(reach));
    }
    bound_per_move(b, r, j, "domain eps_r + eps_c,M (5.95), from t0 + tau1", "l lw 2 lc rgb '#d62728'",
                   [&](std::size_t k, int jj) { return joint(k, jj).tau1.hi; },
                   [&](std::size_t k, int jj) { return joint(k, jj).sigma_r_domain; }, sig);
    figs["joint" + J + "_sigma"] = log_time_plot(
        dir, stem + "_sigma", "Joint " + J + " sliding variable against its reaching bound and domain (Theorem 12)", "|sigma_r| [rad/s]", sig, 1e-9);
  }
  std::vector<Series> torque{with(column([](const TraceSample& x) { return x.tau(0); }), "tau_1", "l lw 1.5"),
                             with(column([](const TraceSample& x) { return x.tau(1); }), "tau_2", "l lw 1.5")};
  figs["torque"] = plot(dir, s.name + "_torque", "set title 'Input torques (like Fig. 5.8a)'\nset xlabel 't [s]'\n"
                        "set ylabel 'N m'\nplot " + series_data(dir, s.name + "_torque.dat", torque) + "\n");
  // The end effector in the plane (forward kinematics (5.149) of the traced joints) and the waypoints.
  Series path{"end effector", "l lw 1.5 lc rgb '#1f77b4'", {}, {}}, points{"waypoints", "p pt 7 ps 1.5 lc rgb '#d62728'", {}, {}};
  for (const auto& x : tr) {
    const core::Vec2 p = plants::forward_kinematics(s.robot, x.q);
    path.x.push_back(p(0)), path.y.push_back(p(1));
  }
  for (const auto& w : s.waypoints) points.x.push_back(w.xy(0)), points.y.push_back(w.xy(1));
  figs["path"] = plot(dir, s.name + "_path", "set title 'End-effector path through the waypoints (like Fig. 5.5)'\nset xlabel 'x [m]'\n"
                      "set ylabel 'y [m]'\nset size ratio -1\nset key below\nplot " +
                      series_data(dir, s.name + "_path.dat", {path, points}) + "\n");
  const double t_end = tr.empty() ? 0 : tr.back().t;
  std::vector<Series> psi{with(column([](const TraceSample& x) { return std::abs(x.psi(0)); }), "|Psi_1|", "l lw 1.5"),
                          with(column([](const TraceSample& x) { return std::abs(x.psi(1)); }), "|Psi_2|", "l lw 1.5"),
                          {"assumed Psi_M", "l dt 2 lw 2 lc rgb '#d62728'", {0, t_end}, {s.joints[0].Psi_M, s.joints[0].Psi_M}},
                          {"certified sup |Psi_1|", "l dt 3 lc rgb '#555555'", {0, t_end}, {b.psi.upper[0], b.psi.upper[0]}},
                          {"certified sup |Psi_2|", "l dt 4 lc rgb '#555555'", {0, t_end}, {b.psi.upper[1], b.psi.upper[1]}}};
  figs["psi"] = log_time_plot(dir, s.name + "_psi", "|Psi_j| against the assumed Psi_M and the certified sup (like Fig. 5.8b)",
                              "rad/s^2", psi, 1e-6);
  return figs;
}

}  // namespace

json robot_section(const Scenario& s, int runs, bool progress, const fs::path& fig_dir, int& exit_code, Engine engine) {
  if (progress) std::cerr << "report: " << s.name << "\n";
  const ScenarioBounds b = compute_bounds(s);
  json sec = {{"kind", "constrained_smc"}, {"scenario", s.name}, {"description", s.description}, {"bounds", bounds_json(s, b)}};
  const ThesisReference ref = thesis_reference(s.thesis, sec["bounds"]["parameters"]["bounds"]);
  const json thesis = ref.effective();
  if (!core::all_hold(b.hypotheses)) {
    sec["error"] = "hypotheses violated: see bounds.hypotheses";
    exit_code = std::max(exit_code, 2);
    return sec;
  }
  const RunResult nominal = simulate(s, b, nominal_setup(s), 50);
  sec["nominal_run"] = run_json(nominal);
  CampaignOptions o;
  o.runs = runs;
  o.threads = 2;
  o.seed = s.seed;
  o.progress = progress;
  o.engine = engine;
  // The campaign and the falsification beside it (as many searched runs as random ones) share the
  // campaign view's bounds.
  const Scenario view = campaign_view(s);
  const ScenarioBounds view_bounds = compute_bounds(view);
  core::require_all(view_bounds.hypotheses);
  const json campaign = run_campaign(view, view_bounds, o);
  sec["campaign"] = campaign;
  const Falsification falsified = falsify(view_bounds, s, {runs, s.seed, "esch", false});
  sec["falsification"] = falsification_json(s, view_bounds, falsified);
  std::vector<SectionClaim> claims = campaign_section_claims(campaign, b.psi_certified, kPsiNotCertified);
  claims.push_back(falsification_claim(falsified.algorithm, "the campaign box", falsified.search, falsified.monte_carlo, s.seed));
  sec["claims"] = section_claims_json(claims);
  // The campaign's and the falsification's exit code come from the section's claims (write_report).
  exit_code = std::max(exit_code, run_exit_code(nominal.assumptions_hold, nominal.passed()));

  json rows = json::array();
  for (std::size_t k = 0; k < b.segments.size(); ++k) {
    const auto& seg = b.segments[k];
    const json tsegs = thesis.is_object() && thesis.contains("segments") ? thesis["segments"] : json::array();
    for (int j = 0; j < 2; ++j) {
      json th = thesis.is_string() ? thesis : json(nullptr);
      for (const auto& ts : tsegs)
        if (ts.value("from", "") == seg.from && ts.value("to", "") == seg.to) th = ts["joints"][j];
      const auto& r = seg.joints[j];
      const double deg = std::numbers::pi / 180;   // the thesis prints degrees; the suite reports radians
      const std::string who = fmt::format("{}->{} joint {}", seg.from, seg.to, j + 1);
      const double reached = nominal.segments.size() > k ? nominal.segments[k].reached_at_s - nominal.segments[k].start_s : -1;
      rows.push_back(row(who + ": sigma_r,M (5.116)", "rad/s", r.sigma_r_M.value, r.sigma_r_M, th, "sigma_r_M", 1));
      rows.push_back(row(who + ": tau1 (5.122)", "s", r.tau1.value, r.tau1, th, "tau1_s", 1));
      rows.push_back(row(who + ": er_M (5.119)", "rad", r.er_M.value, r.er_M, th, "er_M_deg", deg));
      rows.push_back(row(who + ": er_M* (5.126)", "rad", r.er_M_star.value, r.er_M_star, th, "er_M_star_deg", deg));
      rows.push_back(row(who + ": tau2 (5.123)", "s", r.tau2.value, r.tau2, th, "tau2_s", 1));
      rows.push_back(row(who + ": tf - t0 (5.121)", "s", r.tf.value, r.tf, th, "tf_s", 1,
                         reached >= 0 ? json(reached) : json(nullptr)));
      rows.push_back(row(who + ": |q'| bound after tf (5.127)", "rad/s", r.ydot_bound.value, r.ydot_bound, th,
                         "ydot_bound_deg_s", deg));
    }
  }
  // The whole task: the moves run one after the other, each taking at most its slowest joint's tf.
  core::Certified total{0, 0, 0};
  double seen = 0;
  for (std::size_t k = 0; k < b.segments.size(); ++k) {
    const auto& j = b.segments[k].joints;
    total.value += std::max(j[0].tf.value, j[1].tf.value);
    total.lo += std::max(j[0].tf.lo, j[1].tf.lo);
    total.hi += std::max(j[0].tf.hi, j[1].tf.hi);
    if (k < nominal.segments.size()) seen += nominal.segments[k].reached_at_s - nominal.segments[k].start_s;
  }
  if (b.segments.size() > 1)
    rows.push_back(row("whole task: sum of max_j tf over the moves", "s", total.value, total, thesis,
                       "total_time_s", 1, seen));
  const auto& ed = b.segments[0].joints[0].eta_dot_sup;
  rows.push_back(row("sup |eta_dot_ci| (5.169)", "rad/s^2", ed.value, ed, thesis, "eta_dot_sup_rad_s2", 1));
  sec["comparison"] = rows;
  sec["figures"] = figures_for(s, b, nominal, fig_dir);
  sec["figures"]["tightness"] = tightness_figure(fig_dir, s.name, campaign_ratios(campaign), 1e-12);
  return sec;
}

void robot_document(const json& sec, Document& doc) {
  parameters_table(doc, sec["bounds"]["parameters"], sec["bounds"]["thesis_reference"]);
  comparison_table(doc, sec["comparison"], "seen in nominal run");
  psi_table(doc, sec["bounds"]["psi_bound"]);
  const auto& c = sec["campaign"];
  doc.paragraph(fmt::format("Campaign (seed {}, {} engine): {} runs, {} passed, {} bound violations, {} assumption violations.",
                            c["seed"].get<unsigned long long>(), c.value("engine", "scalar"), c["runs"].get<int>(), c["runs_passed"].get<int>(),
                            c["bound_violations"].get<int>(), c["assumption_violations"].get<int>()));
  campaign_worst_table(doc, c);
  falsification_paragraph(doc, sec["falsification"], "Falsification.");
  verdicts_table(doc, sec["nominal_run"]["verdicts"]);
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
