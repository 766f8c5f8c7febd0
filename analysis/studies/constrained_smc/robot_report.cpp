#include "analysis/studies/constrained_smc/robot_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/robot_json.hpp"
#include "core/math.hpp"

namespace smcv::analysis {

namespace {

json figures_for(const Scenario& s, const ScenarioBounds& b, const RunResult& r, const fs::path& dir) {
  const fs::path data = dir / (s.name + "_trace.dat");
  {
    std::ofstream f(data);
    for (const auto& x : r.trace) {
      // which segment: the reference w tells; guaranteed band = er_M of that segment
      double erm[2] = {0, 0};
      for (std::size_t k = 0; k < b.segments.size(); ++k)
        if (x.t >= r.segments[k].start_s)
          for (int j = 0; j < 2; ++j) erm[j] = b.segments[k].joints[j].er_M.value;
      f << fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n", x.t, x.q(0), x.q(1), x.qd(0),
                       x.qd(1), x.w(0), x.w(1), x.tau(0), x.tau(1), x.sigma_r(0), x.sigma_r(1), x.l(0), x.l(1),
                       std::abs(x.psi(0)), std::abs(x.psi(1)), erm[0], erm[1]);
    }
  }
  const std::string d = fmt::format("'{}'", data.filename().string());   // relative: gnuplot runs in dir
  json figs = json::object();
  for (int j = 1; j <= 2; ++j) {
    const int q = 1 + j, qd = 3 + j, w = 5 + j, l = 11 + j, band = 15 + j;
    figs[fmt::format("joint{}_angle", j)] = plot(dir, fmt::format("{}_joint{}_angle", s.name, j), fmt::format(
        "set title 'Joint {} angle and guaranteed error band (like Figs. 5.6-5.7)'\nset xlabel 't [s]'\n"
        "set ylabel 'rad'\nplot {} u 1:{} w l lw 2 t 'q{}', {} u 1:{} w l dt 2 t 'w{}', "
        "{} u 1:(${}+${}) w l lc rgb '#888888' t 'w +/- er_M', {} u 1:(${}-${}) w l lc rgb '#888888' notitle\n",
        j, d, q, j, d, w, j, d, w, band, d, w, band));
    figs[fmt::format("joint{}_velocity", j)] = plot(dir, fmt::format("{}_joint{}_velocity", s.name, j), fmt::format(
        "set title 'Joint {} velocity and constraint bounds (5.151)'\nset xlabel 't [s]'\nset ylabel 'rad/s'\n"
        "plot {} u 1:{} w l lw 2 t 'dq{}/dt', {} u 1:{} w l lc rgb 'red' t '+l_c1', {} u 1:(-${}) w l lc rgb 'red' t '-l_c2'\n",
        j, d, qd, j, d, l, d, l));
  }
  figs["sliding"] = plot(dir, s.name + "_sigma", fmt::format(
      "set title 'Sliding variables sigma_r,j (5.162)'\nset xlabel 't [s]'\nset ylabel 'rad/s'\nset yrange [-2:2]\n"
      "plot {} u 1:10 w l t 'sigma_r,1', {} u 1:11 w l t 'sigma_r,2'\n", d, d));
  figs["torque"] = plot(dir, s.name + "_torque", fmt::format(
      "set title 'Input torques (like Fig. 5.8a)'\nset xlabel 't [s]'\nset ylabel 'N m'\n"
      "plot {} u 1:8 w l t 'tau_1', {} u 1:9 w l t 'tau_2'\n", d, d));
  figs["psi"] = plot(dir, s.name + "_psi", fmt::format(
      "set title '|Psi_j| against the assumed Psi_M and the certified sup (like Fig. 5.8b)'\n"
      "set xlabel 't [s]'\nset ylabel 'rad/s^2'\nplot {} u 1:14 w l t '|Psi_1|', {} u 1:15 w l t '|Psi_2|', "
      "{} w l dt 2 lw 2 t 'Psi_M', {} w l dt 3 t 'certified sup |Psi_1|', {} w l dt 3 t 'certified sup |Psi_2|'\n",
      d, d, s.joints[0].Psi_M, b.psi.upper[0], b.psi.upper[1]));
  return figs;
}

}  // namespace

json robot_section(const Scenario& s, int runs, bool progress, const fs::path& fig_dir, int& exit_code) {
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
  const json campaign = run_campaign(s, o);
  sec["campaign"] = campaign;
  exit_code = std::max({exit_code, run_exit_code(nominal.assumptions_hold, nominal.passed()),
                        campaign_exit_code(campaign)});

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
  return sec;
}

std::string robot_markdown(const json& sec) {
  std::string md = parameters_markdown(sec["bounds"]["parameters"], sec["bounds"]["thesis_reference"]);
    md += "| quantity | unit | suite | certified enclosure | thesis | suite - thesis | seen in nominal run |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : sec["comparison"])
      md += fmt::format("| {} | {} | {} | [{}, {}] | {} | {} | {} |\n", md_cell(r["quantity"]),
                        r["unit"].get<std::string>(), fmt_num(r["suite"]), fmt_num(r["enclosure"][0]),
                        fmt_num(r["enclosure"][1]), fmt_num(r["thesis"]), fmt_num(r["difference"]),
                        fmt_num(r["worst_seen"]));
    md += psi_table(sec["bounds"]["psi_bound"]);
    const auto& c = sec["campaign"];
    md += fmt::format("\nCampaign (seed {}): {} runs, {} passed, {} bound violations, {} assumption violations.\n\n",
                      c["seed"].get<unsigned long long>(), c["runs"].get<int>(), c["runs_passed"].get<int>(),
                      c["bound_violations"].get<int>(), c["assumption_violations"].get<int>());
    md += campaign_worst_markdown(c);
    md += verdicts_markdown(sec["nominal_run"]["verdicts"]);
    md += figures_line(sec);
  return md;
}

}  // namespace smcv::analysis
