#include "analysis/studies/constrained_smc/study.hpp"

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/step_timing.hpp"
#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "controllers/constrained_smc/robot_csmc.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/falsify.hpp"
#include "analysis/studies/constrained_smc/results_json.hpp"
#include "analysis/studies/constrained_smc/robot_design.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/studies/constrained_smc/report.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

// --b-m and --allow-unsafe belong to the safety study.
// Every subcommand of a robot scenario takes --b-m and --allow-unsafe, which only safety scenarios use.
template <class Args>
Scenario load(const Args& o) {
  const Scenario s = load_scenario(o.scenario);
  if (o.b_m) throw core::InvalidParameter(fmt::format("--b-m: scenario {} has no safety block", s.name));
  if (o.allow_unsafe)
    throw core::InvalidParameter(fmt::format("--allow-unsafe: scenario {} has no safety block", s.name));
  return s;
}

int cmd_bounds(const BoundsArgs& o) {
  const auto s = load(o);
  const auto b = compute_bounds(s);
  if (!o.json.empty()) write_json(bounds_json(s, b), o.json);
  require_hypotheses(b.hypotheses);
  if (const std::string why = short_moves(s, b); !why.empty())
    std::cerr << "warning: the claims that apply after tf will not be checked by a simulation: " << why << "\n";
  if (o.json == "-") return 0;
  for (const auto& seg : b.segments)
    for (int j = 0; j < 2; ++j) {
      const auto& r = seg.joints[j];
      std::cout << fmt::format(
          "{}->{} joint {}: sigma_r_M {:.4f} rad/s  er_M {:.6g} rad  er_M* {:.6g} rad  tau1 {:.3f} s  "
          "tau2 {:.3f} s  tf {:.3f} s  |q'| <= {:.6g} rad/s\n",
          seg.from, seg.to, j + 1, r.sigma_r_M.value, r.er_M.value, r.er_M_star.value,
          r.tau1.value, r.tau2.value, r.tf.value, r.ydot_bound.value);
    }
  std::cout << psi_lines(s, b.psi);
  return 0;
}

void require_work(const Scenario& s, long long max_steps) {
  require_steps(fmt::format("simulation.dt_s = {} with simulation.max_segment_s = {} over {} moves", s.dt,
                            s.max_segment_s, s.waypoints.size() - 1),
                steps_per_run(s), max_steps);
}

int cmd_simulate(const SimulateArgs& o) {
  const auto s = load(o);
  require_work(s, o.max_steps);
  const auto b = compute_bounds(s);
  require_hypotheses(b.hypotheses);
  require_meaningful(coarse_tolerances(b), "simulation.dt_s", s.dt, o.accept_coarse_dt);
  const auto r = simulate(s, b, nominal_setup(s), o.csv.empty() ? 0 : 10);
  if (!o.csv.empty()) write_trace_csv(r, o.csv);
  if (!o.json.empty()) write_json(run_json(r), o.json);
  if (o.json != "-") {
    for (const auto& seg : r.segments)
      std::cout << (seg.reached_at_s < 0
                        ? fmt::format("{}->{}: er_M not reached within {} s\n", seg.from, seg.to, s.max_segment_s)
                        : fmt::format("{}->{}: er_M reached after {:.4f} s\n", seg.from, seg.to,
                                      seg.reached_at_s - seg.start_s));
    for (const auto& v : r.verdicts) std::cout << verdict_line(v, 55);
  }
  return run_exit_code(r.assumptions_hold, r.passed());
}

int cmd_verify(const VerifyArgs& o) {
  const auto s = load(o);
  require_work(s, o.max_steps);
  CampaignOptions campaign = o.campaign;
  campaign.identity = scenario_identity("constrained_smc", o.scenario);
  campaign.seed = o.seed.value_or(s.seed);
  const Scenario c = campaign_view(s);
  const ScenarioBounds b = compute_bounds(c);
  require_hypotheses(b.hypotheses);
  require_meaningful(coarse_tolerances(b), "simulation.dt_s", c.dt, o.accept_coarse_dt);
  nlohmann::json summary = run_campaign(c, b, campaign);
  return finish_campaign(summary, o, campaign.seed);
}

int cmd_falsify(const FalsifyArgs& o) {
  const auto s = load(o);
  require_work(s, o.max_steps);
  const int budget = falsify_budget(o);
  const ScenarioBounds b = compute_bounds(campaign_view(s));
  require_hypotheses(b.hypotheses);
  require_meaningful(coarse_tolerances(b), "simulation.dt_s", s.dt, o.accept_coarse_dt);
  const SearchOptions fo{budget, o.seed.value_or(s.seed), o.algorithm, o.progress};
  const Falsification f = falsify(b, s, fo);
  const nlohmann::json j = falsification_json(s, b, f);
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") std::cout << search_lines(fmt::format("search ({}, seed {})", fo.algorithm, fo.seed), f.search, f.monte_carlo);
  return falsify_exit_code(f.search, f.monte_carlo);
}

nlohmann::json design_side_json(const std::array<controllers::CsmcParams, 2>& joints, const ScenarioBounds& b, const std::string& minimize) {
  nlohmann::json j = {{"objective", design_objective(b, minimize)}, {"tf_s", design_objective(b, "tf")}, {"er_M_rad", design_objective(b, "er_M")}};
  for (const auto& p : joints)
    j["joints"].push_back({{"mu_r", p.mu_r}, {"mu_c", p.mu_c}, {"mu_alpha", p.mu_alpha}, {"beta", p.beta}});
  return j;
}

int cmd_design(const DesignArgs& o) {
  const auto s = load_scenario(o.scenario);
  const DesignOptions d = design_options(o, s.seed);
  require_work(s, o.max_steps);
  const RobotDesign r = design_robot(s, d);
  const GainSearch& g = r.search;
  const std::string unit = d.minimize == "tf" ? "s" : "rad";
  nlohmann::json j = design_json(s.name, d, g);
  j["start"] = design_side_json(r.start, r.start_bounds, d.minimize);
  j["best"] = design_side_json(r.best, r.best_bounds, d.minimize);
  j["torque_limit"] = {{"tau_max_Nm", {s.tau_max(0), s.tau_max(1)}},
                       {"checked", "by the confirming campaign's runs (an assumption of each run), not certified"}};
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") {
    std::cout << design_lines(s.name, d, g, s.dt, gains_text(r.start[0]), unit);
    if (g.found) {
      std::cout << fmt::format("  designed:       {} <= {:.6g} {} ({}); confirmed by {} runs (seed {}), |tau| <= {:g} / {:g} N m checked by "
                               "them\n", d.minimize, g.best_objective, unit, gains_text(r.best[0]), d.confirm_runs, d.seed, s.tau_max(0),
                               s.tau_max(1));
      for (const auto& seg : r.best_bounds.segments)
        for (int k = 0; k < 2; ++k)
          std::cout << fmt::format("    {}->{} joint {}: tau1 {:.4g} s, tau2 {:.4g} s, tf {:.4g} s, er_M {:.6g} rad\n", seg.from, seg.to, k + 1,
                                   seg.joints[k].tau1.hi, seg.joints[k].tau2.hi, seg.joints[k].tf.hi, seg.joints[k].er_M.hi);
    }
  }
  if (!o.out.empty() && g.found) write_text(o.out, scenario_with(o.scenario, {r.best[0], r.best[1]}), "--out");
  return g.found ? 0 : 1;
}

// The runs and the horizon of bench's campaign call: enough run-steps to time, few enough for a short call.
constexpr int kBenchRuns = 8;
constexpr double kBenchHorizonS = 0.5;

int cmd_bench(const BenchArgs& o) {
  const auto s = load_scenario(o.scenario);
  require_work(s, o.max_steps);
  const ScenarioBounds b = compute_bounds(s);
  require_hypotheses(b.hypotheses);
  const core::Vec2 w = s.waypoints[1].q;
  // The controller at the first waypoint, the speeds' sign flipped every call (the law's branches vary).
  auto ctrl = std::make_shared<controllers::RobotCsmc>(s.joints, s.bound, s.robot);
  auto q = std::make_shared<core::Vec2>(s.waypoints[0].q);
  auto qd = std::make_shared<core::Vec2>(0.01, -0.01);
  // The closed loop from the nominal start: one sampling interval of the nominal run per call.
  auto loop_ctrl = std::make_shared<controllers::RobotCsmc>(s.joints, s.bound, s.robot);
  auto x = std::make_shared<plants::RobotState>(plants::RobotState{s.waypoints[0].q, core::Vec2::Zero()});
  // The campaign's run-step: kBenchRuns seeded runs of kBenchHorizonS each, batched where this machine can.
  Scenario c = campaign_view(s);
  c.run_to_tf = false, c.hold_s = 0, c.max_segment_s = kBenchHorizonS;
  c.waypoints.resize(2);
  const ScenarioBounds cb = compute_bounds(c);
  auto setups = std::make_shared<std::vector<RunSetup>>();
  for (int i = 0; i < kBenchRuns; ++i) setups->push_back(draw_run(c, c.seed, i));
  const bool batched = batch_supports(c);
  auto campaign = [c, cb, setups, batched] {
    return batched ? simulate_batch(c, cb, *setups) : [&] {
      std::vector<RunResult> r;
      for (const auto& u : *setups) r.push_back(simulate(c, cb, u));
      return r;
    }();
  };
  double run_steps = 0;
  for (const auto& r : campaign())
    for (const auto& seg : r.segments) run_steps += std::round((seg.end_s - seg.start_s) / c.dt);
  const std::vector<TimedStep> steps{
      {"controller step", "Algorithm 3 on both joints (5.161)-(5.165) and the computed torque (5.152)",
       [ctrl, q, qd, w] {
         *qd = -*qd;
         ctrl->step(*q, *qd, w);
       }},
      {"closed-loop step", "the controller, the robot (5.147) under the held torque, one Euler step of dt",
       [loop_ctrl, x, w, dt = s.dt, robot = s.robot] {
         const plants::JointTrig trig = plants::joint_trig(x->q);
         const core::Vec2 tau = loop_ctrl->step(x->q, x->qd, w, trig);
         const core::Vec2 acc = plants::acceleration(robot, trig, x->qd, tau, 0.0);
         *x = euler_step(*x, plants::RobotState{x->qd, acc}, dt);   // sampled_loop.hpp, as the simulators
       }},
      {"campaign run-step", fmt::format("{} seeded runs of {} s, {} engine, monitors included", kBenchRuns, kBenchHorizonS,
                                        batched ? fmt::format("batched ({})", batch_isa().name) : "scalar"),
       [campaign] { campaign(); }, run_steps}};
  return bench_command("constrained_smc", s.name, steps, o);
}

}  // namespace

Study constrained_smc_study() {
  Study s;
  s.kind = "constrained_smc";
  s.schema = constrained_smc_schema;
  s.validate = [](const std::string& path, long long max_steps) { require_work(load_scenario(path), max_steps); };
  s.title = "Section 5.1: constrained SMC on the two-link robot";
  s.builtin_scenarios = {"prop16_A_to_B.yaml", "prop17_B_to_C.yaml", "pick_and_place.yaml"};
  s.bounds = cmd_bounds;
  s.simulate = cmd_simulate;
  s.verify = cmd_verify;
  s.falsify = cmd_falsify;
  s.design = cmd_design;
  s.bench = cmd_bench;
  s.report_section = [](const std::string& path, const ReportContext& c, int& exit_code) {
    const Scenario s = load_scenario(path);
    require_work(s, c.max_steps);
    return robot_section(s, c.runs, c.progress, c.fig_dir, exit_code, c.engine);
  };
  s.report_document = robot_document;
  return s;
}

}  // namespace smcv::analysis
