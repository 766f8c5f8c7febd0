#include "analysis/plant_study/plant_study.hpp"

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/command_output.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "analysis/common/step_timing.hpp"
#include "analysis/plant_study/plant_design.hpp"
#include "analysis/plant_study/plant_relay.hpp"
#include "analysis/plant_study/plant_report.hpp"
#include "analysis/plant_study/plant_simulation.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"
#include "analysis/studies/siso_csmc/study.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

struct Context {
  std::string kind;
  PlantLoader loader;
  LoadedPlant load(const std::string& path, bool allow_unsafe, const std::optional<double>& b_m = std::nullopt) const {
    if (b_m) throw core::InvalidParameter(fmt::format("--b-m: a {} scenario has no safety block", kind));
    return loader(path, allow_unsafe);
  }
};

void require_work(const PlantScenario& s, double runs, long long max_steps) {
  require_steps(fmt::format("simulation.steps = {} x {} runs", s.loop.steps, runs), static_cast<double>(s.loop.steps) * runs, max_steps);
}

bool hypotheses_hold(const PlantScenario& s) { return s.relay || core::all_hold(plant_hypotheses(s.loop)); }

// What the runs of the scenario's law are checked against, with every check before work made.
struct LawChecks {
  std::optional<SisoChecks> csmc;
  std::optional<RelayDesign> relay;
  PlantRun run;   // the claimed law's run
};
LawChecks law_checks(const PlantModel& m, const PlantScenario& s, bool accept_coarse_dt) {
  LawChecks l;
  if (s.relay) {
    l.relay = relay_design(m, s);
    require_hypotheses(l.relay->hypotheses);
    l.run = [&m, &s, d = *l.relay](const PlantSetup& x) { return simulate_relay(m, s, d, d, x); };
  } else {
    l.csmc = checked_siso(s.loop, accept_coarse_dt);
    l.run = [&m, &s, c = *l.csmc](const PlantSetup& x) { return simulate_plant(m, s, c, x); };
  }
  return l;
}

int cmd_bounds(const Context& x, const BoundsArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, o.allow_unsafe, o.b_m);
  const PlantModel& m = *loaded.model;
  const PlantScenario& s = loaded.scenario;
  if (s.relay) {
    const RelayDesign d = relay_design(m, s);
    if (!o.json.empty()) write_json(relay_bounds_json(x.kind, m, s, d), o.json);
    require_hypotheses(d.hypotheses);
    if (o.json != "-") std::cout << relay_bounds_lines(m, s, d);
    return 0;
  }
  const SisoChecks c = siso_checks(s.loop);
  if (!o.json.empty()) write_json(plant_bounds_json(x.kind, m, s, c), o.json);
  require_hypotheses(c.bounds.hypotheses);
  if (o.json != "-") std::cout << plant_bounds_lines(m, s, c);
  return unsafe_exit_code(0, hypotheses_hold(s));
}

int cmd_simulate(const Context& x, const SimulateArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, o.allow_unsafe, o.b_m);
  const PlantModel& m = *loaded.model;
  const PlantScenario& s = loaded.scenario;
  require_work(s, 1, o.max_steps);
  const LawChecks l = law_checks(m, s, o.accept_coarse_dt);
  const PlantSetup setup = draw_plant_run(s, s.loop.seed, 0);
  PlantTrace trace;
  PlantTrace* t = o.csv.empty() ? nullptr : &trace;
  const SisoRun r = l.relay ? simulate_relay(m, s, *l.relay, *l.relay, setup, t) : simulate_plant(m, s, *l.csmc, setup, t);
  if (!o.csv.empty()) write_text(o.csv, plant_csv(m, trace), "--csv");
  if (!o.json.empty()) write_json(siso_run_json(r), o.json);
  if (o.json != "-") {
    std::cout << fmt::format("{}: run 0 of seed {} from {}\n", s.loop.name, s.loop.seed, setup_text(m, setup));
    for (const auto& v : r.verdicts) std::cout << verdict_line(v, 30);
    if (!r.assumptions_hold) std::cout << "  assumptions: " << r.assumption_detail << "\n";
  }
  return unsafe_exit_code(run_exit_code(r.assumptions_hold, r.passed), hypotheses_hold(s));
}

int cmd_verify(const Context& x, const VerifyArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, o.allow_unsafe, o.b_m);
  const PlantModel& m = *loaded.model;
  const PlantScenario& s = loaded.scenario;
  require_work(s, o.campaign.runs, o.max_steps);
  const LawChecks l = law_checks(m, s, o.accept_coarse_dt);
  CampaignOptions campaign = o.campaign;
  campaign.identity = scenario_identity(x.kind, o.scenario);
  campaign.seed = o.seed.value_or(s.loop.seed);
  nlohmann::json summary = run_plant_campaign(s, s.loop.name, l.run, l.csmc ? short_horizon(s.loop, *l.csmc) : "", campaign);
  return unsafe_exit_code(finish_campaign(summary, o, campaign.seed), hypotheses_hold(s));
}

int cmd_falsify(const Context& x, const FalsifyArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, o.allow_unsafe, o.b_m);
  const PlantModel& m = *loaded.model;
  const PlantScenario& s = loaded.scenario;
  const int budget = falsify_budget(o);
  require_work(s, 2.0 * budget, o.max_steps);
  const LawChecks l = law_checks(m, s, o.accept_coarse_dt);
  const SearchOptions so{budget, o.seed.value_or(s.loop.seed), o.algorithm, o.progress};
  const PlantFalsification f = falsify_plant(s, l.run, so);
  if (!o.json.empty()) write_json(plant_falsification_json(m, s, f), o.json);
  if (o.json != "-") std::cout << search_lines(fmt::format("search ({}, seed {})", so.algorithm, so.seed), f.search, f.monte_carlo);
  return unsafe_exit_code(falsify_exit_code(f.search, f.monte_carlo), hypotheses_hold(s));
}

int cmd_reach(const Context& x, const ReachArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, o.allow_unsafe);
  const PlantScenario& s = loaded.scenario;
  if (s.relay)
    throw core::InvalidParameter(fmt::format("{}: reach proves Algorithms 2-3's constraint (5.31)-(5.32); the scenario gives the relay", s.loop.name));
  if (s.loop.max_boxes == 0)
    throw core::InvalidParameter(fmt::format("{}: reach needs a reach: block (steps, cell_er, cell_ydot, split, snap_every, max_boxes)",
                                             s.loop.name));
  const SisoChecks c = checked_siso(s.loop, false);   // reach takes no --accept-coarse-dt
  return reach_command(s.loop, c.constraint, hypotheses_hold(s), o, x.kind);
}

// The steps of bench's campaign call: one seeded run over this many sampling steps (or the horizon).
constexpr long long kBenchRunSteps = 2000;

int cmd_bench(const Context& x, const BenchArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, false);
  auto model = loaded.model;
  auto s = std::make_shared<const PlantScenario>(loaded.scenario);
  require_work(*s, 1, o.max_steps);
  const LawChecks l = law_checks(*model, *s, false);
  auto setup = std::make_shared<const PlantSetup>(draw_plant_run(*s, s->loop.seed, 0));
  // A campaign's run-step: run 0 of the scenario's seed over at most kBenchRunSteps steps.
  auto shortened = std::make_shared<PlantScenario>(*s);
  shortened->loop.steps = std::min(s->loop.steps, kBenchRunSteps);
  auto run = s->relay ? PlantRun([model, shortened, d = *l.relay](const PlantSetup& u) { return simulate_relay(*model, *shortened, d, d, u); })
                      : PlantRun([model, shortened, c = *l.csmc](const PlantSetup& u) { return simulate_plant(*model, *shortened, c, u); });
  std::vector<TimedStep> steps;
  if (!s->relay) {
    const auto variant = s->loop.ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical;
    auto ctrl = std::make_shared<controllers::Csmc>(s->loop.params, variant);
    auto state = std::make_shared<core::Vec2>(s->loop.initial.er_lo, 0.01);   // (er, y') at the start
    steps.push_back({"controller step", fmt::format("Algorithm {} on (er, y'), the bound (5.151) and its rate", s->loop.ideal ? 2 : 3),
                     [ctrl, state, s] {
                       (*state)(1) = -(*state)(1);
                       siso_input(*ctrl, s->loop, *state);
                     }});
    auto loop_ctrl = std::make_shared<controllers::Csmc>(s->loop.params, variant);
    auto xs = std::make_shared<Eigen::VectorXd>(Eigen::Map<const Eigen::VectorXd>(setup->x0.data(), static_cast<Eigen::Index>(setup->x0.size())));
    steps.push_back({"closed-loop step", "the relative-degree form at the sample, the controller, the plant's f + g u under the held input, one RK4 step",
                     [model, loop_ctrl, xs, s, setup] {
                       const plants::RelativeDegreeForm<double> f = model->form(xs->data(), setup->p.data());
                       const double u = siso_input(*loop_ctrl, s->loop, {s->w - f.y, f.ydot});
                       auto field = [&](const Eigen::VectorXd& y) { return plant_field(*model, setup->p.data(), y, u); };
                       *xs = rk4_step(*xs, field(*xs), s->loop.dt, field);
                     }});
  }
  steps.push_back({"campaign run-step", fmt::format("run 0 of seed {} over {} steps, its monitors and assumptions included", s->loop.seed,
                                                    shortened->loop.steps),
                   [run, setup] { run(*setup); }, static_cast<double>(shortened->loop.steps)});
  return bench_command(x.kind, s->loop.name, steps, o);
}

int cmd_design(const Context& x, const DesignArgs& o) {
  const LoadedPlant loaded = x.load(o.scenario, false);
  const PlantModel& m = *loaded.model;
  const PlantScenario& s = loaded.scenario;
  const DesignOptions d = design_options(o, s.loop.seed);
  require_work(s, static_cast<double>(d.confirm_runs) * d.confirm_candidates, o.max_steps);
  const DesignResult r = design_plant(m, s, d);
  const GainSearch& g = r.search;
  const std::string unit = d.minimize == "tf" ? "s" : m.output.unit;
  nlohmann::json j = design_json(s.loop.name, d, g);
  j["start"] = {{"objective", r.start.objective}, {"tf_s", r.start.bounds.tf.hi}, {"er_M", r.start.bounds.er_M.hi}};
  j["best"] = {{"objective", r.best.objective}, {"tf_s", r.best.bounds.tf.hi}, {"er_M", r.best.bounds.er_M.hi},
               {"mu_r", r.best.params.mu_r}, {"mu_c", r.best.params.mu_c}, {"mu_alpha", r.best.params.mu_alpha},
               {"beta", r.best.params.beta}};
  j["input_limit"] = "checked by the confirming campaign's runs (an assumption of each run), not certified";
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") {
    std::cout << design_lines(s.loop.name, d, g, s.loop.dt, gains_text(r.start.params), unit);
    if (g.found)
      std::cout << fmt::format("  designed:       {} <= {:.6g} {} ({}); certified tf <= {:.6g} s, er_M <= {:.6g} {}; confirmed by {} runs "
                               "(seed {}), the input limit {} {} checked by them\n", d.minimize, r.best.objective, unit,
                               gains_text(r.best.params), r.best.bounds.tf.hi, r.best.bounds.er_M.hi, m.output.unit, d.confirm_runs, d.seed,
                               m.input.hi, m.input.unit);
  }
  if (!o.out.empty() && g.found) write_text(o.out, scenario_with(o.scenario, {r.best.params}), "--out");
  return g.found ? 0 : 1;
}

}  // namespace

Study plant_study(const std::string& kind, const std::string& title, std::shared_ptr<const schema::Section> schema,
                  PlantLoader loader) {
  auto x = std::make_shared<Context>(Context{kind, std::move(loader)});
  Study st;
  st.kind = kind;
  st.title = title;
  st.schema = [schema]() -> const schema::Section& { return *schema; };
  st.validate = [x](const std::string& path, long long max_steps) { require_work(x->load(path, false).scenario, 1, max_steps); };
  st.bounds = [x](const BoundsArgs& o) { return cmd_bounds(*x, o); };
  st.simulate = [x](const SimulateArgs& o) { return cmd_simulate(*x, o); };
  st.verify = [x](const VerifyArgs& o) { return cmd_verify(*x, o); };
  st.reach = [x](const ReachArgs& o) { return cmd_reach(*x, o); };
  st.bench = [x](const BenchArgs& o) { return cmd_bench(*x, o); };
  st.falsify = [x](const FalsifyArgs& o) { return cmd_falsify(*x, o); };
  st.design = [x](const DesignArgs& o) { return cmd_design(*x, o); };
  st.report_section = [x](const std::string& path, const ReportContext& ctx, int&) {
    const LoadedPlant loaded = x->load(path, false);
    require_work(loaded.scenario, 4.0 * ctx.runs + 1, ctx.max_steps);
    return plant_section(x->kind, *loaded.model, loaded.scenario, ctx);
  };
  st.report_document = plant_document;
  return st;
}

Study plant_study(PlantModel model, const std::string& kind, const std::string& title) {
  auto shared = std::make_shared<const PlantModel>(std::move(model));
  auto schema = plant_schema(*shared, kind, title);
  return plant_study(kind, title, schema, [shared, schema, kind](const std::string& path, bool allow_unsafe) {
    return LoadedPlant{shared, load_plant_scenario(*shared, kind, *schema, path, allow_unsafe)};
  });
}

}  // namespace smcv::analysis
