#include "analysis/studies/hrc_safety/study.hpp"

#include <iostream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "analysis/common/step_timing.hpp"
#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/hrc_safety/safety_batched.hpp"
#include "controllers/safety/safe_robot_csmc.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"
#include "analysis/studies/hrc_safety/falsify.hpp"
#include "analysis/studies/hrc_safety/results_json.hpp"
#include "analysis/studies/hrc_safety/report.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

// The scenario, with the stop-zone size overridden by --b-m when given.
template <class Args>
SafetyScenario load(const Args& o) {
  const auto s = load_safety_scenario(o.scenario);
  return o.b_m ? with_stop_zone_size(s, *o.b_m) : s;
}

void require_work(const SafetyScenario& s, long long max_steps) {
  require_steps(fmt::format("simulation.dt_s = {} with safety.max_time_s = {}", s.task.dt, s.safety.max_time_s),
                safety_steps_per_run(s), max_steps);
}

// Every hypothesis is required; with --allow-unsafe the stop-zone size condition (5.228) may fail
// (the negative control), loudly. Returns whether every hypothesis holds (else the command exits 2 after it ran).
bool require_safety(const std::vector<core::Hypothesis>& hs, bool allow_unsafe) {
  std::vector<core::Hypothesis> required;
  for (const auto& h : hs) {
    if (allow_unsafe && h.equation == std::string("(5.228)")) {
      if (!h.holds)
        std::cerr << fmt::format("smcverify: --allow-unsafe: {} {} does not hold ({}); Theorem 20 does "
                                 "not apply, runs are reported as assumption violated\n", h.id, h.equation, h.detail);
      continue;
    }
    required.push_back(h);
  }
  require_hypotheses(required);
  return required.size() == hs.size() || core::all_hold(hs);
}

int cmd_bounds(const BoundsArgs& o) {
  const auto s = load(o);
  const auto b = compute_safety_bounds(s);
  if (!o.json.empty()) write_json(safety_bounds_json(s, b), o.json);
  const bool hold = require_safety(b.hypotheses, o.allow_unsafe);
  if (o.json == "-") return unsafe_exit_code(0, hold);
  const auto& t = b.theorem;
  std::cout << fmt::format(
      "q'_M {:.6g} rad/s (5.230)  speed at collision <= {:.6g} m/s (5.229)\n"
      "tau {:.6g} s (5.232), {:.6g} s (5.244)  b required {:.6g} m (5.228), b = {} m\n"
      "er_M {:.6g} rad (5.236)  largest admissible v_oc,M for this b {:.6g} m/s, limited by {}\n",
      t.qdot_M.value, t.v_collision.value, t.tau.value, t.tau_proof.value, t.b_required.value,
      s.safety.b, t.er_M.value, t.v_max_admissible, t.v_max_binding);
  std::cout << psi_lines(s.task, b.psi);
  return unsafe_exit_code(0, hold);
}

int cmd_simulate(const SimulateArgs& o) {
  const auto s = load(o);
  require_work(s, o.max_steps);
  const auto b = compute_safety_bounds(s);
  require_safety(b.hypotheses, o.allow_unsafe);
  require_meaningful(coarse_safety_tolerances(b), "simulation.dt_s", s.task.dt, o.accept_coarse_dt);
  const auto r = simulate_safety(s, b, nominal_safety_setup(s), o.csv.empty() ? 0 : 20);
  if (!o.csv.empty()) write_safety_trace_csv(r, o.csv);
  if (!o.json.empty()) write_json(safety_run_json(r), o.json);
  if (o.json != "-") {
    for (const auto& v : r.verdicts) std::cout << verdict_line(v, 75);
    std::cout << fmt::format("collision: {}, worst speed {:.4g} m/s; longest stay in S {:.3f} s; end {:.3f} s\n",
                             r.collided ? "yes" : "no", r.worst_collision_speed, r.longest_stay_s, r.end_s);
    std::cout << (r.reached_at_s < 0 ? std::string("last waypoint not held within er_M by the end\n")
                                     : fmt::format("last waypoint held within er_M from {:.4f} s\n", r.reached_at_s));
  }
  return run_exit_code(r.assumptions_hold, r.passed());
}

int cmd_verify(const VerifyArgs& o) {
  const auto c = campaign_view(load(o));
  require_work(c, o.max_steps);
  const auto b = compute_safety_bounds(c);
  require_safety(b.hypotheses, o.allow_unsafe);
  require_meaningful(coarse_safety_tolerances(b), "simulation.dt_s", c.task.dt, o.accept_coarse_dt);
  CampaignOptions campaign = o.campaign;
  campaign.identity = scenario_identity("hrc_safety", o.scenario);
  campaign.identity["b_m"] = c.safety.b;
  campaign.identity["allow_unsafe"] = o.allow_unsafe;
  campaign.seed = o.seed.value_or(c.task.seed);
  nlohmann::json summary = run_safety_campaign(c, b, campaign);
  const int code = finish_campaign(summary, o, campaign.seed);
  if (o.json != "-")
    std::cout << fmt::format("{} runs with a collision, {} above the bound {:.4g} m/s; worst collision speed {:.4g} m/s\n",
                             summary["collisions"].get<int>(), summary["collisions_above_bound"].get<int>(),
                             summary["v_collision_bound_m_s"].get<double>(),
                             summary["worst_collision_speed_m_s"].get<double>());
  // The contact verdict (5.229) allows its one-step tolerance; a collision above the bound itself
  // fails the campaign too (as before the exit-code contract).
  return code == 0 && summary["collisions_above_bound"].get<int>() > 0 ? 1 : code;
}

// Falsification over the campaign box and a pursuing obstacle; with --allow-unsafe and a stop zone below
// (5.228) the search is the negative control (falsify.hpp).
int cmd_falsify(const FalsifyArgs& o) {
  const auto c = campaign_view(load(o));
  const int budget = falsify_budget(o);
  require_work(c, o.max_steps);
  const auto b = compute_safety_bounds(c);
  const bool hold = require_safety(b.hypotheses, o.allow_unsafe);
  require_meaningful(coarse_safety_tolerances(b), "simulation.dt_s", c.task.dt, o.accept_coarse_dt);
  const SearchOptions so{budget, o.seed.value_or(c.task.seed), o.algorithm, o.progress};
  const SafetyFalsification f = falsify_safety(b, c, so, !b.theorem.b_sufficient);
  const nlohmann::json j = safety_falsification_json(c, f);
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-")
    std::cout << search_lines(fmt::format("search ({}, seed {}{})", so.algorithm, so.seed, f.negative_control ? ", negative control" : ""),
                              f.search, f.monte_carlo);
  return unsafe_exit_code(falsify_exit_code(f.search, f.monte_carlo), hold);
}

// The runs of bench's campaign call.
constexpr int kSafetyBenchRuns = 4;

int cmd_bench(const BenchArgs& o) {
  const SafetyScenario s = load_safety_scenario(o.scenario);
  require_work(s, o.max_steps);
  const SafetyScenarioBounds b = compute_safety_bounds(s);
  require_safety(b.hypotheses, false);
  const core::Vec2 w = s.task.waypoints[1].q, p_oc = s.safety.obstacle_start;
  // The supervisor at the first waypoint with the obstacle at its start, at rest; the speeds' sign
  // flipped every call.
  auto ctrl = std::make_shared<controllers::SafeRobotCsmc>(s.task.joints, s.safety.contour, s.safety.b, s.task.robot);
  auto q = std::make_shared<core::Vec2>(s.task.waypoints[0].q);
  auto qd = std::make_shared<core::Vec2>(0.01, -0.01);
  auto loop_ctrl = std::make_shared<controllers::SafeRobotCsmc>(s.task.joints, s.safety.contour, s.safety.b, s.task.robot);
  auto x = std::make_shared<plants::RobotState>(plants::RobotState{s.task.waypoints[0].q, core::Vec2::Zero()});
  const SafetyScenario c = campaign_view(s);
  const SafetyScenarioBounds cb = compute_safety_bounds(c);
  auto setups = std::make_shared<std::vector<SafetyRunSetup>>();
  for (int i = 0; i < kSafetyBenchRuns; ++i) setups->push_back(draw_safety_run(c, c.task.seed, i));
  const bool batched = batch_supports(c.task);
  auto campaign = [c, cb, setups, batched] {
    if (batched) return simulate_safety_batch(c, cb, *setups);
    std::vector<SafetyRunResult> r;
    for (const auto& u : *setups) r.push_back(simulate_safety(c, cb, u));
    return r;
  };
  double run_steps = 0;
  for (const auto& r : campaign()) run_steps += std::round(r.end_s / c.task.dt);
  const std::vector<TimedStep> steps{
      {"controller step", "Algorithm 4's stop zone, the contour graph (5.198), Algorithm 3 on both joints, (5.152)",
       [ctrl, q, qd, w, p_oc] {
         *qd = -*qd;
         ctrl->step(*q, *qd, w, p_oc, core::Vec2::Zero());
       }},
      {"closed-loop step", "the supervisor, the robot (5.147) under the held torque, one Euler step (the obstacle at rest)",
       [loop_ctrl, x, w, p_oc, dt = s.task.dt, robot = s.task.robot] {
         const plants::JointTrig trig = plants::joint_trig(x->q);
         const core::Vec2 tau = loop_ctrl->step(x->q, x->qd, w, p_oc, core::Vec2::Zero(), trig);
         const core::Vec2 acc = plants::acceleration(robot, trig, x->qd, tau, 0.0);
         *x = euler_step(*x, plants::RobotState{x->qd, acc}, dt);   // sampled_loop.hpp, as the simulators
       }},
      {"campaign run-step", fmt::format("{} seeded campaign runs to their end, {} engine, the obstacle and monitors included",
                                        kSafetyBenchRuns, batched ? fmt::format("batched ({})", batch_isa().name) : "scalar"),
       [campaign] { campaign(); }, run_steps}};
  return bench_command("hrc_safety", s.task.name, steps, o);
}

}  // namespace

Study hrc_safety_study() {
  Study s;
  s.kind = "hrc_safety";
  s.schema = hrc_safety_schema;
  s.validate = [](const std::string& path, long long max_steps) {
    const SafetyScenario sc = load_safety_scenario(path);
    require_work(sc, max_steps);
    with_stop_zone_size(sc, 2 * sc.safety.b);   // --b-m and the negative control build this view
  };
  s.title = "Section 5.2: human-robot safety concept";
  s.builtin_scenarios = {"prop21_safety.yaml"};
  s.bounds = cmd_bounds;
  s.simulate = cmd_simulate;
  s.verify = cmd_verify;
  s.falsify = cmd_falsify;
  s.bench = cmd_bench;
  s.report_section = [](const std::string& path, const ReportContext& c, int& exit_code) {
    const SafetyScenario s = load_safety_scenario(path);
    require_work(s, c.max_steps);
    return safety_section(s, c.runs, c.progress, c.fig_dir, exit_code, c.engine);
  };
  s.report_document = safety_document;
  return s;
}

}  // namespace smcv::analysis
