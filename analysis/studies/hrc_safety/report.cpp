#include "analysis/studies/hrc_safety/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"
#include "analysis/common/robustness_search.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"
#include "analysis/studies/hrc_safety/falsify.hpp"
#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/constrained_smc/results_json.hpp"
#include "analysis/studies/hrc_safety/results_json.hpp"
#include "analysis/common/command_output.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/report/decimation.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/hrc_safety/simulation.hpp"
#include "core/math.hpp"
#include "proofs_check/safety/stop_zone_exact.hpp"

namespace smcv::analysis {

namespace {

// Robot, stop zone (exact CGAL outline), safety disk, obstacle at the stop-zone events, its path
// and the contact points: like Figs. 5.9-5.12.
std::string geometry_figure(const SafetyScenario& s, const SafetyRunResult& r, const fs::path& dir,
                            const std::string& name, const std::string& title) {
  const auto& f = s.safety;
  const fs::path data = dir / (name + ".dat");
  const double D = safety_graph(s).disk_radius;
  std::ostringstream out;
  auto block = [&](auto&& write) {
    write();
    out << "\n\n";
  };
  std::vector<StopEvent> events = r.events;
  if (events.empty()) events.push_back({0, true, s.task.waypoints[0].q, f.obstacle_start});
  if (events.size() > 2) events.resize(2);
  int index = 0;
  std::string plots;
  for (const auto* w : {&s.task.waypoints.front(), &s.task.waypoints.back()}) {
    const auto links = controllers::robot_links(s.task.robot.d1, s.task.robot.d2, w->q);
    block([&] { out << "0 0\n" << links.elbow.transpose() << "\n" << links.tip.transpose() << "\n"; });
    plots += fmt::format("'{}' i {} w lp lw 1 pt 6 lc rgb '#999999' t 'robot at WP-{}', ", data.filename().string(), index++, w->name);
  }
  const char* colors[] = {"#1f77b4", "#d62728"};
  for (std::size_t k = 0; k < events.size(); ++k) {
    const auto& e = events[k];
    const auto links = controllers::robot_links(s.task.robot.d1, s.task.robot.d2, e.q);
    block([&] { out << "0 0\n" << links.elbow.transpose() << "\n" << links.tip.transpose() << "\n"; });
    block([&] {
      for (const auto& p : proofs_check::ExactStopZone(s.task.robot.d1, s.task.robot.d2, f.b, e.q).outline(0.02))
        out << p.transpose() << "\n";
    });
    block([&] {
      for (int i = 0; i <= 100; ++i) {
        const double a = 2 * std::numbers::pi * i / 100;
        out << e.p_oc(0) + f.ro * std::cos(a) << " " << e.p_oc(1) + f.ro * std::sin(a) << "\n";
      }
    });
    const std::string what = e.entry ? fmt::format("entry t = {:.2f} s", e.t) : fmt::format("exit t = {:.2f} s", e.t);
    plots += fmt::format("'{}' i {} w lp lw 3 pt 7 lc rgb '{}' t 'robot at {}', ", data.filename().string(), index, colors[k], what);
    plots += fmt::format("'{}' i {} w l lw 1.5 lc rgb '{}' t 'stop zone S (CGAL)', ", data.filename().string(), index + 1, colors[k]);
    plots += fmt::format("'{}' i {} w l dt 2 lc rgb '{}' t 'obstacle O', ", data.filename().string(), index + 2, colors[k]);
    index += 3;
  }
  block([&] {   // a path in the plane: decimated like a curve (min_max_indices)
    std::vector<double> px, py;
    for (const auto& p : r.obstacle_path) px.push_back(p(0)), py.push_back(p(1));
    for (std::size_t i : min_max_indices(px, py, kFigureBins)) out << px[i] << " " << py[i] << "\n";
  });
  plots += fmt::format("'{}' i {} w l lc rgb '#888888' t 'obstacle centre path', ", data.filename().string(), index++);
  block([&] {   // contact points drawn as marks: one per pixel at most
    std::set<std::pair<long, long>> drawn;
    const double pixel = 2 * (D + 1.5) / kFigureBins;
    for (const auto& p : r.contact_points)
      if (drawn.insert({std::lround(p(0) / pixel), std::lround(p(1) / pixel)}).second) out << p.transpose() << "\n";
    if (r.contact_points.empty()) out << "NaN NaN\n";
  });
  plots += fmt::format("'{}' i {} w p pt 6 ps 0.6 lc rgb 'black' t 'contact points', ", data.filename().string(), index++);
  write_text(data, out.str(), "--out");
  return plot(dir, name, fmt::format(
      "set title '{}'\nset size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\nset object 1 circle at 0,0 size {} fs empty border lc rgb '#2ca02c'\n"
      "plot {}NaN w l lc rgb '#2ca02c' t 'safety disk D'\n",
      title, -D - 1.5, D + 1.5, -D - 0.5, D + 2.5, D, plots));
}

json figures(const SafetyScenario& s, const SafetyScenarioBounds& b, const SafetyRunResult& nominal,
             const SafetyRunResult& adversarial, const fs::path& dir) {
  const auto& tr = nominal.trace;
  auto column = [&](std::string title, std::string style, auto f) {
    Series c{std::move(title), std::move(style), {}, {}};
    for (const auto& x : tr) c.x.push_back(x.t), c.y.push_back(f(x));
    return c;
  };
  const double t_end = tr.empty() ? 0 : tr.back().t;
  auto level = [&](std::string title, std::string style, double v) { return Series{std::move(title), std::move(style), {0, t_end}, {v, v}}; };
  json figs = json::object();
  figs["geometry"] = geometry_figure(s, nominal, dir, s.task.name + "_geometry",
                                     "Nominal run: obstacle enters and leaves the stop zone (like Figs. 5.11-5.12)");
  figs["geometry_adversarial"] = geometry_figure(s, adversarial, dir, s.task.name + "_geometry_pursuit",
                                                 "Campaign run with a pursuing obstacle: contact points");
  const double vb = b.theorem.v_collision.hi;
  const std::vector<Series> speed{
      column("max v_r (exact)", "l lw 2", [](const SafetyTraceSample& x) { return x.v_fastest; }),
      column("max|dq_j/dt|(d1+2d2)", "l dt 2", [](const SafetyTraceSample& x) { return x.v_bound; }),
      level(fmt::format("q_{{M}}(d1+2d2) = {:.4g} m/s (5.229)", vb), "l lw 2 lc rgb 'red'", vb),
      column("p_{oc} in S", "l lc rgb '#aaaaaa'", [](const SafetyTraceSample& x) { return x.in_stop_zone ? 0.5 : 0.0; })};
  figs["speed"] = plot(dir, s.task.name + "_speed",
      "set title 'Fastest robot point: exact (5.273), its bound (5.274), q_{M}(d1+2d2) (5.229) (like Fig. 5.14)'\n"
      "set xlabel 't [s]'\nset ylabel 'm/s'\nset logscale y\nset format y '10^{%L}'\nset yrange [1e-6:1]\nset key below\nplot " +
      series_data(dir, s.task.name + "_speed.dat", speed, 1e-12) + "\n");
  const std::vector<Series> torque{column("tau_1", "l lw 1.5", [](const SafetyTraceSample& x) { return x.tau(0); }),
                                   column("tau_2", "l lw 1.5", [](const SafetyTraceSample& x) { return x.tau(1); }),
                                   column("p_{oc} in S", "l lc rgb '#aaaaaa' axes x1y2",
                                          [](const SafetyTraceSample& x) { return x.in_stop_zone ? 1.0 : 0.0; })};
  figs["torque"] = plot(dir, s.task.name + "_torque", "set title 'Input torques, the stop zone entered and left (like Fig. 5.15a)'\n"
                        "set xlabel 't [s]'\nset ylabel 'N m'\nset y2range [-0.1:3]\nset key below\nplot " +
                        series_data(dir, s.task.name + "_torque.dat", torque) + "\n");
  for (int j = 0; j < 2; ++j) {
    const std::string J = std::to_string(j + 1);
    const std::vector<Series> joint{
        column("dq" + J + "/dt", "l lw 2", [j](const SafetyTraceSample& x) { return x.qd(j); }),
        column("+l_c1", "l lc rgb 'red'", [](const SafetyTraceSample& x) { return x.l; }),
        column("-l_c2", "l lc rgb 'red'", [](const SafetyTraceSample& x) { return -x.l; }),
        column("q" + J + " [rad]", "l dt 2 axes x1y2", [j](const SafetyTraceSample& x) { return x.q(j); }),
        column("w" + J + " after Algorithm 4 [rad]", "l dt 3 axes x1y2", [j](const SafetyTraceSample& x) { return x.w(j); })};
    figs["joint" + J] = plot(dir, s.task.name + "_joint" + J,
        "set title 'Joint " + J + ": velocity against the contour-graph bounds, set point (like Fig. 5.13)'\n"
        "set xlabel 't [s]'\nset ylabel 'rad/s'\nset y2label 'rad'\nset y2tics\nset key below\nplot " +
        series_data(dir, s.task.name + "_joint" + J + ".dat", joint) + "\n");
  }
  const std::vector<Series> psi{
      column("max_j |Psi_j|", "l lw 1.5", [](const SafetyTraceSample& x) { return std::max(std::abs(x.psi(0)), std::abs(x.psi(1))); }),
      level("Psi_M", "l dt 2 lw 2 lc rgb 'red'", s.task.joints[0].Psi_M),
      level("certified sup |Psi_1|", "l dt 3 lc rgb '#555555'", b.psi.upper[0])};
  figs["psi"] = plot(dir, s.task.name + "_psi", "set title 'max_j |Psi_j| against Psi_M and the certified sup (like Fig. 5.15b)'\n"
                     "set xlabel 't [s]'\nset ylabel 'rad/s^2'\nset key below\nplot " + series_data(dir, s.task.name + "_psi.dat", psi) + "\n");
  return figs;
}

}  // namespace

json safety_section(const SafetyScenario& s, int runs, bool progress, const fs::path& fig_dir, int& exit_code,
                    Engine engine) {
  if (progress) std::cerr << "report: " << s.task.name << "\n";
  const SafetyScenarioBounds b = compute_safety_bounds(s);
  json sec = {{"kind", "hrc_safety"}, {"scenario", s.task.name}, {"description", s.task.description}, {"safety_section", true},
              {"bounds", safety_bounds_json(s, b)}};
  if (!core::all_hold(b.hypotheses)) {
    sec["error"] = "hypotheses violated: see bounds.hypotheses";
    exit_code = std::max(exit_code, 2);
    return sec;
  }
  const SafetyRunResult nominal = simulate_safety(s, b, nominal_safety_setup(s), 100);
  sec["nominal_run"] = safety_run_json(nominal);

  const SafetyScenario c = campaign_view(s);
  const SafetyScenarioBounds bc = compute_safety_bounds(c);
  if (!core::all_hold(bc.hypotheses)) {
    sec["error"] = "campaign hypotheses violated (payload / friction ranges): see campaign_bounds";
    sec["campaign_bounds"] = safety_bounds_json(c, bc);
    exit_code = std::max(exit_code, 2);
    return sec;
  }
  CampaignOptions o;
  o.runs = runs;
  o.threads = 2;
  o.seed = s.task.seed;
  o.progress = progress;
  o.engine = engine;
  const json campaign = run_safety_campaign(c, bc, o);
  sec["campaign"] = campaign;
  // The falsification beside it: as many searched runs (a pursuing obstacle, falsify.hpp).
  const SafetyFalsification searched = falsify_safety(bc, c, {runs, s.task.seed, "esch", false}, false);
  sec["falsification"] = safety_falsification_json(c, searched);
  const std::string box = "the campaign box with pursuing obstacles";
  std::vector<SectionClaim> claims = campaign_section_claims(campaign, bc.psi_certified, kPsiNotCertified);
  const int above = campaign["collisions_above_bound"].get<int>();
  claims.push_back(decided_claim("every collision slower than v_collision, without tolerance", "(5.229)",
                                 above > 0 ? core::ClaimOutcome::kExceeded : core::ClaimOutcome::kHolds,
                                 fmt::format("{} collisions, {} above {:.4g} m/s; worst {:.4g} m/s", campaign["collisions"].get<int>(),
                                             above, campaign["v_collision_bound_m_s"].get<double>(),
                                             campaign["worst_collision_speed_m_s"].get<double>()),
                                 fmt::format("{} runs, campaign seed {}", campaign["runs"].get<int>(), s.task.seed)));
  claims.push_back(falsification_claim(searched.algorithm, box, searched.search, searched.monte_carlo, s.task.seed));
  // The campaign's, the collisions' and the falsification's exit code come from the section's claims.
  exit_code = std::max(exit_code, run_exit_code(nominal.assumptions_hold, nominal.passed()));
  if (s.safety.negative_control_b > 0) {
    const SafetyScenario n = with_stop_zone_size(c, s.safety.negative_control_b);
    CampaignOptions on = o;
    on.runs = std::max(8, runs / 2);
    const SafetyScenarioBounds bn = compute_safety_bounds(n);
    sec["negative_control"] = run_safety_campaign(n, bn, on);
    const SafetyFalsification nf = falsify_safety(bn, n, {on.runs, s.task.seed, "esch", false}, true);
    sec["negative_control"]["falsification"] = safety_falsification_json(n, nf);
    claims.push_back(negative_campaign_claim(sec["negative_control"]));
    claims.push_back(falsification_claim(nf.algorithm, box, nf.search, nf.monte_carlo, s.task.seed));
    claims.back().negative_control = true;
  }
  sec["claims"] = section_claims_json(claims);

  // One pursuit run of the campaign, replayed for its geometry.
  const auto& kinds = c.safety.campaign_paths;
  int pursuit = 0;
  for (int k = 0; k < static_cast<int>(kinds.size()); ++k)
    if (kinds[k] == "pursuit") pursuit = k;
  const SafetyRunResult adversarial = simulate_safety(c, bc, draw_safety_run(c, o.seed, pursuit));

  const auto& t = b.theorem;
  const double deg = std::numbers::pi / 180;   // the thesis prints degrees; the suite reports radians
  const json th = thesis_reference(s.task.thesis, sec["bounds"]["parameters"]["bounds"]).effective();
  json rows = json::array();
  const auto& f = s.safety;
  rows.push_back(row("m v_oc,M, bound of |eta_dot_ci| (5.266)", "rad/s^2", t.eta_dot_bound,
                     {t.eta_dot_bound, t.eta_dot_bound, t.eta_dot_bound}, th, "eta_dot_bound", 1));
  const double eta_low = f.contour.l_low - controllers::eps_c_max(s.task.joints[0]);
  rows.push_back(row("l_low - eps_c, floor of eta_ci (5.267)", "rad/s", eta_low, {eta_low, eta_low, eta_low}, th, "eta_low", 1));
  rows.push_back(row("q'_M (5.230), (5.268)", "rad/s", t.qdot_M.value, t.qdot_M, th, "qdot_M_deg_s", deg));
  rows.push_back(row("speed bound at collision q'_M (d1 + 2 d2) (5.229), (5.269)", "m/s", t.v_collision.value,
                     t.v_collision, th, "v_collision_bound_m_s", 1, campaign["worst_collision_speed_m_s"]));
  rows.push_back(row("tau = max tau1 + max tau2 (5.232), (5.270)", "s", t.tau.value, t.tau, th, "tau_s", 1));
  rows.push_back(row("tau of the proof, max (tau1 + tau2) (5.244)", "s", t.tau_proof.value, t.tau_proof, th, "tau_s", 1));
  rows.push_back(row("required b (5.228), (5.271)", "m", t.b_required.value, t.b_required, th, "b_required_m", 1));
  rows.push_back(row("b", "m", f.b, {f.b, f.b, f.b}, th, "b_m", 1));
  rows.push_back(row("er_M (5.236), (5.272)", "rad", t.er_M.value, t.er_M, th, "er_M_deg", deg));
  for (int j = 0; j < 2; ++j) {
    const auto& jb = t.joints[j];
    const std::string who = fmt::format("joint {}: ", j + 1);
    rows.push_back(row(who + "tau1 (5.233)", "s", jb.tau1.value, jb.tau1, nullptr, "", 1));
    rows.push_back(row(who + "er_M* (5.235)", "rad", jb.er_M_star.value, jb.er_M_star, nullptr, "", 1));
    rows.push_back(row(who + "tau2 (5.234)", "s", jb.tau2.value, jb.tau2, nullptr, "", 1));
  }
  rows.push_back(row(fmt::format("largest admissible v_oc,M for b = {} m, limited by {}", f.b, t.v_max_binding), "m/s",
                     t.v_max_admissible, {t.v_max_admissible, t.v_max_admissible, t.v_max_admissible}, nullptr, "", 1));
  sec["comparison"] = rows;
  sec["figures"] = figures(s, b, nominal, adversarial, fig_dir);
  sec["figures"]["tightness"] = tightness_figure(fig_dir, s.task.name, campaign_ratios(campaign), 1e-12);
  return sec;
}

void safety_document(const json& sec, Document& doc) {
  parameters_table(doc, sec["bounds"]["parameters"], sec["bounds"]["thesis_reference"]);
  comparison_table(doc, sec["comparison"], "worst seen in campaign");
  const auto& sb = sec["bounds"]["safety"];
  doc.paragraph(fmt::format("(5.262): sup v_r / Omega over all q2 and |q_j'| <= Omega lies in [{}, {}] (interval "
                            "branch-and-bound, {} boxes); the thesis's factor d1 + 2 d2 = {} is attained, so it is tight.",
                            fmt_num(sb["point_speed_bracket"]["lower"]), fmt_num(sb["point_speed_bracket"]["upper"]),
                            sb["point_speed_bracket"]["boxes"].get<int>(), fmt_num(sb["point_speed_bracket"]["claimed"])));
  psi_table(doc, sec["bounds"]["psi_bound"]);
  const auto& n = sec["nominal_run"];
  doc.paragraph("Nominal run (the scripted path of the scenario):");
  doc.table({"event", "t [s]"});
  for (const auto& e : n["stop_zone_events"])
    doc.row({fmt::format("obstacle centre {} S", e["entry"].get<bool>() ? "enters" : "leaves"), fmt::format("{:.3f}", e["t_s"].get<double>())});
  doc.row({"WP-B held within er_M from", fmt_num(n["reached_at_s"])});
  doc.paragraph(fmt::format("Longest stay in S {:.3f} s; collision: {}.", n["longest_stay_s"].get<double>(),
                            n["collided"].get<bool>() ? "yes" : "no"));
  verdicts_table(doc, n["verdicts"]);
  auto campaign_blocks = [&](const json& c, const std::string& title) {
    doc.paragraph(fmt::format("{} (seed {}, b = {} m, {} engine): {} runs, {} passed, {} bound violations, {} assumption violations; "
                              "{} runs with a collision, {} above the bound {} m/s; worst collision speed {} m/s.",
                              title, c["seed"].get<unsigned long long>(), fmt_num(c["b_m"]), c.value("engine", "scalar"), c["runs"].get<int>(),
                              c["runs_passed"].get<int>(), c["bound_violations"].get<int>(), c["assumption_violations"].get<int>(),
                              c["collisions"].get<int>(), c["collisions_above_bound"].get<int>(),
                              fmt_num(c["v_collision_bound_m_s"]), fmt_num(c["worst_collision_speed_m_s"])));
    doc.table({"obstacle path", "runs", "passed", "runs with a collision", "worst collision speed [m/s]"});
    for (const auto& [kind, k] : c["by_obstacle"].items())
      doc.row({kind, std::to_string(k["runs"].get<int>()), std::to_string(k["runs_passed"].get<int>()),
               std::to_string(k["collisions"].get<int>()), fmt_num(k["worst_collision_speed_m_s"])});
  };
  campaign_blocks(sec["campaign"], "Campaign");
  campaign_worst_table(doc, sec["campaign"]);
  falsification_paragraph(doc, sec["falsification"], "Falsification.");
  if (sec.contains("negative_control")) {
    campaign_blocks(sec["negative_control"], "Negative control, stop zone below (5.228), run with --allow-unsafe semantics");
    falsification_paragraph(doc, sec["negative_control"]["falsification"], "Falsification of the negative control.");
  }
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
