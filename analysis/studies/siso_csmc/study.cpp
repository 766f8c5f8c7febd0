#include "analysis/studies/siso_csmc/study.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <tuple>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/command_output.hpp"
#include "analysis/common/interrupt.hpp"
#include "analysis/common/json_helpers.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "analysis/common/step_timing.hpp"
#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
#include "analysis/studies/siso_csmc/falsify.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"
#include "analysis/studies/siso_csmc/report.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

SisoScenario load(const std::string& path, bool allow_unsafe, const std::optional<double>& b_m = std::nullopt) {
  const SisoScenario s = load_siso_scenario(path, allow_unsafe);
  if (b_m) throw core::InvalidParameter(fmt::format("--b-m: scenario {} has no safety block", s.name));
  return s;
}

void require_work(const SisoScenario& s, double runs, long long max_steps) {
  require_steps(fmt::format("simulation.steps = {} x {} runs", s.steps, runs), static_cast<double>(s.steps) * runs, max_steps);
}

int cmd_bounds(const BoundsArgs& o) {
  const SisoScenario s = load(o.scenario, o.allow_unsafe, o.b_m);
  const SisoChecks c = siso_checks(s);
  if (!o.json.empty()) write_json(siso_bounds_json(s, c), o.json);
  require_hypotheses(c.bounds.hypotheses);
  if (const std::string why = short_horizon(s, c); !why.empty())
    std::cerr << "warning: the claims that apply after tf will not be checked by a simulation: " << why << "\n";
  const bool hold = core::all_hold(plant_hypotheses(s));
  if (o.json == "-") return unsafe_exit_code(0, hold);
  const auto& b = c.bounds;
  std::cout << fmt::format("{}: sigma_r_M {:.6g} y/s  tau1 {:.4g} s  er_M {:.6g} y  er_M* {:.6g} y  tau2 {:.4g} s  tf {:.4g} s  "
                           "|y'| <= {:.6g} y/s after tf; constraint tolerance {:.3g} y/s ({})\n",
                           s.name, b.sigma_r_M.value, b.tau1.value, b.er_M.value, b.er_M_star.value, b.tau2.value, b.tf.value,
                           b.ydot_bound.value, c.constraint.value, c.constraint.rule);
  return unsafe_exit_code(0, hold);
}

int cmd_simulate(const SimulateArgs& o) {
  const SisoScenario s = load(o.scenario, o.allow_unsafe, o.b_m);
  require_work(s, 1, o.max_steps);
  const SisoChecks c = checked_siso(s, o.accept_coarse_dt);
  const SisoSetup x = draw_siso_run(s, s.seed, 0);
  const SisoRun r = simulate_siso(s, c, x.start, x.disturbance, !o.csv.empty());
  if (!o.csv.empty()) {
    const std::string csv = write_siso_csv(s, r, x.disturbance);
    write_text(o.csv, csv, "--csv");
  }
  if (!o.json.empty()) write_json(siso_run_json(r), o.json);
  if (o.json != "-") {
    std::cout << fmt::format("{}: run 0 of seed {} from er = {:.6g}, y' = {:.6g}\n", s.name, s.seed, x.start.er, x.start.ydot);
    for (const auto& v : r.verdicts) std::cout << verdict_line(v, 30);
  }
  return unsafe_exit_code(run_exit_code(r.assumptions_hold, r.passed), core::all_hold(plant_hypotheses(s)));
}

int cmd_verify(const VerifyArgs& o) {
  const SisoScenario s = load(o.scenario, o.allow_unsafe, o.b_m);
  require_work(s, o.campaign.runs, o.max_steps);
  const SisoChecks c = checked_siso(s, o.accept_coarse_dt);
  CampaignOptions campaign = o.campaign;
  campaign.identity = scenario_identity("siso_csmc", o.scenario);
  campaign.seed = o.seed.value_or(s.seed);
  nlohmann::json summary = run_siso_campaign(s, c, campaign);
  return unsafe_exit_code(finish_campaign(summary, o, campaign.seed), core::all_hold(plant_hypotheses(s)));
}

int cmd_falsify(const FalsifyArgs& o) {
  const SisoScenario s = load(o.scenario, o.allow_unsafe, o.b_m);
  const int budget = falsify_budget(o);
  require_work(s, 2.0 * budget, o.max_steps);
  const SisoChecks c = checked_siso(s, o.accept_coarse_dt);
  const SearchOptions so{budget, o.seed.value_or(s.seed), o.algorithm, o.progress};
  const SisoFalsification f = falsify_siso(c, s, so);
  const nlohmann::json j = siso_falsification_json(s, f);
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") std::cout << search_lines(fmt::format("search ({}, seed {})", so.algorithm, so.seed), f.search, f.monte_carlo);
  return unsafe_exit_code(falsify_exit_code(f.search, f.monte_carlo), core::all_hold(plant_hypotheses(s)));
}

int cmd_bench(const BenchArgs& o) {
  auto s = std::make_shared<const SisoScenario>(load(o.scenario, false, std::nullopt));
  require_work(*s, 1, o.max_steps);
  auto c = std::make_shared<const SisoChecks>(checked_siso(*s, false));
  auto x = std::make_shared<const SisoSetup>(draw_siso_run(*s, s->seed, 0));
  const auto variant = s->ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical;
  auto ctrl = std::make_shared<controllers::Csmc>(s->params, variant);
  auto state = std::make_shared<core::Vec2>(x->start.er, 0.01);
  auto loop_ctrl = std::make_shared<controllers::Csmc>(s->params, variant);
  auto loop_state = std::make_shared<core::Vec2>(x->start.er, x->start.ydot);
  const std::vector<TimedStep> steps{
      {"controller step", fmt::format("Algorithm {} on (er, y'), the bound (5.151) and its rate", s->ideal ? 2 : 3),
       [ctrl, state, s] {
         (*state)(1) = -(*state)(1);
         siso_input(*ctrl, *s, *state);
       }},
      {"closed-loop step", "the controller and (5.33) under run 0's first Psi, Gamma, one Euler step of dt",
       [loop_ctrl, loop_state, s, x] {
         const double u = siso_input(*loop_ctrl, *s, *loop_state);
         *loop_state = euler_step(*loop_state, siso_field(*loop_state, {u, x->disturbance.psi_at(0), x->disturbance.gamma_at(0)}), s->dt);
       }},
      {"campaign run-step", fmt::format("run 0 of seed {} over its {} steps, its monitors included", s->seed, s->steps),
       [s, c, x] { simulate_siso(*s, *c, x->start, x->disturbance); }, static_cast<double>(s->steps)}};
  return bench_command("siso_csmc", s->name, steps, o);
}

int cmd_reach(const ReachArgs& o) {
  const SisoScenario s = load(o.scenario, o.allow_unsafe);
  const SisoChecks c = checked_siso(s, false);   // reach takes no --accept-coarse-dt
  return reach_command(s, c.constraint, core::all_hold(plant_hypotheses(s)), o, "siso_csmc");
}

}  // namespace

constexpr long long kMaxReachSteps = 10000000;

int reach_command(const SisoScenario& s, const Tolerance& constraint, bool assumptions_hold, const ReachArgs& o, const std::string& kind) {
  const long long steps = o.steps.value_or(s.reach_steps);
  if (steps < 1 || steps > kMaxReachSteps)
    throw core::InvalidParameter("--steps", static_cast<double>(steps), fmt::format("must be in [1, {}]", kMaxReachSteps), "reach horizon");
  require_steps("reach --steps", static_cast<double>(steps), o.max_steps);
  constexpr int kThreads = 2;
  const double memory = o.max_memory_bytes > 0 ? o.max_memory_bytes
                        : 0.25 * static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  SisoScenario bounded = s;
  bounded.reach_steps = steps;
  if (const double need = reach_memory_bound_bytes(bounded, kThreads); need > memory)
    throw core::InvalidParameter(fmt::format("reach.max_boxes = {}: the pavings may hold up to {:.3g} GB, above --max-memory "
                                             "{:.3g} GB: lower reach.max_boxes (or coarsen reach.cell_er, reach.cell_ydot), "
                                             "or raise --max-memory", s.max_boxes, need / 1e9, memory / 1e9));
  watch_interrupts();
  const ReachResult r = reach(s, constraint, {steps, kThreads, o.progress, nullptr});
  nlohmann::json j = reach_json(s, r);
  j["kind"] = kind;
  j["assumptions_hold"] = assumptions_hold;
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") std::cout << reach_lines(j);
  if (r.failure == "interrupted") {
    std::cerr << fmt::format("smcverify: interrupted: the constraint is proved up to step {} of {} (written above); exit {}\n",
                             r.steps_proved, r.steps, kInterruptedExit);
    return kInterruptedExit;
  }
  return unsafe_exit_code(r.proved ? 0 : 1, assumptions_hold);
}

Study siso_csmc_study() {
  Study st;
  st.kind = "siso_csmc";
  st.schema = siso_csmc_schema;
  st.validate = [](const std::string& path, long long max_steps) { require_work(load_siso_scenario(path), 1, max_steps); };
  st.title = "Section 5.1.2: the relative-degree-two SISO family, falsification and interval reachability";
  st.builtin_scenarios = {"siso_constrained.yaml", "siso_ideal.yaml"};
  st.bounds = cmd_bounds;
  st.simulate = cmd_simulate;
  st.verify = cmd_verify;
  st.falsify = cmd_falsify;
  st.reach = cmd_reach;
  st.bench = cmd_bench;
  st.report_section = [](const std::string& path, const ReportContext& ctx, int&) {
    const SisoScenario s = load_siso_scenario(path);
    require_work(s, 2.0 * ctx.runs + 9, ctx.max_steps);
    return siso_section(s, ctx);
  };
  st.report_document = siso_document;
  return st;
}

}  // namespace smcv::analysis
