// Control-loop cost of the constrained SMC (names as in DESIGN.md). Setup stays out of the timed loops;
// inputs vary per iteration and results go through DoNotOptimize.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/falsify.hpp"
#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "analysis/studies/sliding_observers/input_affine_check.hpp"
#include "controllers/constrained_smc/csmc.hpp"
#include "controllers/constrained_smc/incremona.hpp"
#include "controllers/constrained_smc/robot_csmc.hpp"
#include "analysis/studies/cm_smc/scenario.hpp"
#include "analysis/studies/model_free/compare.hpp"
#include "controllers/adaptive_smc/cm_smc.hpp"
#include "controllers/adaptive_smc/edwards_shtessel.hpp"
#include "controllers/adaptive_smc/huang_asmc.hpp"
#include "controllers/adaptive_smc/plestan_asmc.hpp"
#include "controllers/higher_order_smc/arbitrary_order.hpp"
#include "controllers/higher_order_smc/super_twisting.hpp"
#include "controllers/linear_smc/integral_tracking.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "controllers/model_free/min_ls.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"
#include "controllers/terminal_smc/fast_terminal.hpp"
#include "controllers/terminal_smc/terminal_chain.hpp"
#include "controllers/linear_smc/output_feedback.hpp"
#include "controllers/model_free/predictive.hpp"
#include "analysis/studies/cstr_filters/filter_tuning.hpp"
#include "analysis/studies/hrc_safety/safety_batched.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"
#include "analysis/studies/hrc_safety/simulation.hpp"
#include "controllers/safety/safe_robot_csmc.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "estimators/narx/narx_identifier.hpp"
#include "estimators/sliding_observers/barbot_observer.hpp"
#include "estimators/sliding_observers/edwards_spurgeon.hpp"
#include "estimators/sliding_observers/input_affine_observer.hpp"
#include "estimators/sliding_observers/levant_differentiator.hpp"
#include "estimators/sliding_observers/utkin_observer.hpp"
#include "estimators/sliding_observers/walcott_zak.hpp"
#include "numerics/ipopt_problem.hpp"
#include "plants/cstr_filter_model.hpp"
#include "proofs_check/constrained_smc/csmc_bounds.hpp"
#include "proofs_check/safety/stop_zone_exact.hpp"

using namespace smcv;

namespace {
const std::string kAtoB = std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml";
const std::string kProp21 = std::string(SMCV_SOURCE_DIR) + "/scenarios/prop21_safety.yaml";

// 256 random configurations and points around the arm, cycled through by the geometry benchmarks.
struct GeometryCases {
  std::vector<core::Vec2> q, p;
  GeometryCases() {
    core::Rng rng = core::make_rng(20261213, 7);
    for (int k = 0; k < 256; ++k) {
      q.emplace_back(core::uniform(rng, -3, 3), core::uniform(rng, -3, 3));
      p.emplace_back(core::uniform(rng, -2.5, 2.5), core::uniform(rng, -2.5, 2.5));
    }
  }
};
}

static void BM_CsmcJointStep(benchmark::State& state) {   // Algorithm 3, one joint
  controllers::Csmc c(analysis::load_scenario(kAtoB).joints[0]);   // Table 5.3
  double er = 0.5, yd = 0.1;
  for (auto _ : state) {
    er = er > 0.001 ? er * 0.999 : 0.5;
    yd = -yd;
    benchmark::DoNotOptimize(c.step({er, yd, {0.5, 0.5}, {0.2, 0.2}}));
  }
}
BENCHMARK(BM_CsmcJointStep);

static void BM_RobotClosedLoopStep(benchmark::State& state) {   // both joints, (5.152), dynamics, Euler
  const analysis::Scenario s = analysis::load_scenario(kAtoB);   // Tables 5.1-5.3, (5.151)
  const plants::TwoLinkParams p = s.robot;
  controllers::RobotCsmc ctrl(s.joints, s.bound, p);
  core::Vec2 q(0.4627, -0.8957), qd(0, 0);
  const core::Vec2 w(2.9474, -1.0947);
  const double dt = 1e-4;
  for (auto _ : state) {
    const plants::JointTrig trig = plants::joint_trig(q);   // as simulate(): shared by (5.152) and (5.147)
    const core::Vec2 tau = ctrl.step(q, qd, w, trig);
    const core::Vec2 qdd = plants::acceleration(p, trig, qd, tau, 0.0);
    q += dt * qd;
    qd += dt * qdd;
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_RobotClosedLoopStep);

static void BM_SimulateAtoB(benchmark::State& state) {   // until er_M reached + hold, dt = 0.1 ms
  analysis::Scenario s = analysis::load_scenario(kAtoB);
  s.run_to_tf = false;
  const auto b = analysis::compute_bounds(s);
  const auto setup = analysis::nominal_setup(s);
  for (auto _ : state) benchmark::DoNotOptimize(analysis::simulate(s, b, setup).segments.size());
}
BENCHMARK(BM_SimulateAtoB)->Unit(benchmark::kMillisecond);

static void BM_Theorem14(benchmark::State& state) {   // arg 1: certified roots, 0: Ipopt only
  const analysis::Scenario s = analysis::load_scenario(kAtoB);
  proofs_check::JointProblem pr;
  pr.params = s.joints[0];
  pr.bound = s.bound;   // (5.151), Section 5.1.5
  pr.mu_e = pr.params.eta_m * 1.4142135623730951 / 100;
  pr.initial = {2.4847, 2.4847, 0, 0};
  pr.certify = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(proofs_check::theorem14(pr).tf.value);
}
BENCHMARK(BM_Theorem14)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

static void BM_Campaign(benchmark::State& state) {   // runs per second, 1 and 2 threads
  analysis::Scenario s = analysis::campaign_view(analysis::load_scenario(kAtoB));
  s.run_to_tf = false;
  const auto bounds = analysis::compute_bounds(s);   // setup: bounds once, runs timed
  analysis::CampaignOptions o;
  o.runs = 16;
  o.threads = static_cast<int>(state.range(0));
  o.progress = false;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::run_campaign(s, bounds, o).size());
  state.counters["runs_per_s"] = benchmark::Counter(16.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Campaign)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// A -> B campaigns over the numpy baseline's horizon (bench/csmc_campaign_numpy.py RUNS 0.5):
// every run stops after 0.5 s = 5000 steps. Args: threads, engine (1 batched, 0 scalar), runs. Counter
// ns_per_run_step = wall time / (runs x steps), the campaign machinery (draws, JSON lines) included.
static void BM_CampaignBatched(benchmark::State& state) {
  analysis::Scenario s = analysis::campaign_view(analysis::load_scenario(kAtoB));
  s.run_to_tf = false;
  s.max_segment_s = 0.5;
  const auto bounds = analysis::compute_bounds(s);
  const auto probe = analysis::simulate(s, bounds, analysis::draw_run(s, 16, 0));
  const double steps = std::round(probe.segments.back().end_s / s.dt);   // the same for every run
  analysis::CampaignOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.engine = state.range(1) != 0 ? analysis::Engine::kBatched : analysis::Engine::kScalar;
  o.runs = static_cast<int>(state.range(2));
  o.seed = 16;
  o.progress = false;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::run_campaign(s, bounds, o).size());
  state.counters["ns_per_run_step"] = benchmark::Counter(
      o.runs * steps * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_run"] = steps;
}
BENCHMARK(BM_CampaignBatched)
    ->ArgNames({"threads", "batched", "runs"})
    ->Args({1, 1, 4096})->Args({2, 1, 4096})->Args({1, 0, 256})->Args({2, 0, 256})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The batched kernels alone (no campaign machinery), 256 A -> B runs over 0.5 s, one thread. Arg: the
// kernel, 0 = avx512bw, 1 = avx2 (skipped where this machine lacks it).
static void BM_SimulateBatch(benchmark::State& state) {
  static const char* const kIsa[] = {"avx512bw", "avx2"};
  const char* isa = kIsa[state.range(0)];
  const auto isas = analysis::available_batch_isas();
  if (std::none_of(isas.begin(), isas.end(), [&](const auto& i) { return std::string(i.name) == isa; }))
    return state.SkipWithError("this machine lacks the instruction set");
  analysis::Scenario s = analysis::campaign_view(analysis::load_scenario(kAtoB));
  s.run_to_tf = false;
  s.max_segment_s = 0.5;
  const auto bounds = analysis::compute_bounds(s);
  std::vector<analysis::RunSetup> setups;
  for (int i = 0; i < 256; ++i) setups.push_back(analysis::draw_run(s, 16, i));
  double steps = 0;
  for (auto _ : state) {
    const auto results = analysis::simulate_batch(s, bounds, setups, isa);
    steps = 256 * std::round(results[0].segments.back().end_s / s.dt);
  }
  state.SetLabel(isa);
  state.counters["ns_per_run_step"] = benchmark::Counter(steps * static_cast<double>(state.iterations()) * 1e-9,
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulateBatch)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Falsification of A -> B at budget 200: ESCH's search (box and disturbance) and as many
// random runs, each run until er_M is reached + hold (run_to_tf off, as BM_SimulateAtoB).
static void BM_FalsifyAtoB(benchmark::State& state) {
  analysis::Scenario s = analysis::load_scenario(kAtoB);
  s.run_to_tf = false;
  const auto bounds = analysis::compute_bounds(analysis::campaign_view(s));
  for (auto _ : state) benchmark::DoNotOptimize(analysis::falsify(bounds, s, {200, 16, "esch", false}).search.simulations);
  state.counters["simulations"] = 400;
}
BENCHMARK(BM_FalsifyAtoB)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Interval reachability of scenarios/siso_constrained.yaml over a fixed horizon of 100 steps, 2 threads.
static void BM_ReachSiso(benchmark::State& state) {
  const auto s = analysis::load_siso_scenario(SMCV_SOURCE_DIR "/scenarios/siso_constrained.yaml");
  const auto c = analysis::siso_checks(s);
  long long maps = 0;
  for (auto _ : state) {
    const auto r = analysis::reach(s, c.constraint, {100, 2, false, nullptr});
    maps = r.box_maps;
    benchmark::DoNotOptimize(r.proved);
  }
  state.counters["box_steps_per_s"] = benchmark::Counter(static_cast<double>(maps) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReachSiso)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_StopZoneExact(benchmark::State& state) {   // CGAL union of S1..S5 + one membership query
  const GeometryCases cases;
  std::size_t k = 0;
  for (auto _ : state) {
    const proofs_check::ExactStopZone zone(0.6, 0.4, 1.75, cases.q[k % 256]);
    benchmark::DoNotOptimize(zone.contains(cases.p[k % 256]));
    ++k;
  }
}
BENCHMARK(BM_StopZoneExact)->Unit(benchmark::kMicrosecond);

static void BM_StopZoneFast(benchmark::State& state) {   // the control loop's test: links + 2 segment distances
  const GeometryCases cases;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto links = controllers::robot_links(0.6, 0.4, cases.q[k % 256]);
    benchmark::DoNotOptimize(controllers::in_stop_zone(links, cases.p[k % 256], 1.75));
    ++k;
  }
}
BENCHMARK(BM_StopZoneFast);

static void BM_SafetySupervisorStep(benchmark::State& state) {   // Algorithm 4 + contour graph + Alg. 3 x2 + (5.152)
  const analysis::SafetyScenario s = analysis::load_safety_scenario(kProp21);   // Tables 5.4-5.5
  controllers::SafeRobotCsmc ctrl(s.task.joints, s.safety.contour, s.safety.b, s.task.robot);
  const core::Vec2 w(2.6828, 1.6125), qd(0.05, -0.04), v(0, -1);
  core::Vec2 q(0.4627, -0.8957), obstacle(-0.5, 4.0);
  for (auto _ : state) {
    obstacle(1) = obstacle(1) > 1.0 ? obstacle(1) - 1e-4 : 4.0;   // in and out of D and S
    benchmark::DoNotOptimize(ctrl.step(q, qd, w, obstacle, v).data());
  }
}
BENCHMARK(BM_SafetySupervisorStep);

static void BM_SimulateProp21(benchmark::State& state) {   // the scripted run of Fig. 5.11, dt = 0.05 ms
  const analysis::SafetyScenario s = analysis::load_safety_scenario(kProp21);
  const auto b = analysis::compute_safety_bounds(s);
  const auto setup = analysis::nominal_safety_setup(s);
  for (auto _ : state) benchmark::DoNotOptimize(analysis::simulate_safety(s, b, setup).end_s);
}
BENCHMARK(BM_SimulateProp21)->Unit(benchmark::kMillisecond);

// Proposition 21's campaign runs (seed 21, every obstacle kind), 16 of them on one thread: arg 1 the
// batched safety engine (best kernel), 0 the scalar one. Counter ns_per_run_step over the runs' steps.
static void BM_SafetyRunsBatched(benchmark::State& state) {
  if (state.range(0) != 0 && analysis::available_batch_isas().empty())
    return state.SkipWithError("no AVX2 here");
  const analysis::SafetyScenario s = analysis::campaign_view(analysis::load_safety_scenario(kProp21));
  const auto b = analysis::compute_safety_bounds(s);
  std::vector<analysis::SafetyRunSetup> setups;
  for (int i = 0; i < 16; ++i) setups.push_back(analysis::draw_safety_run(s, 21, i));
  double steps = 0;
  for (auto _ : state) {
    std::vector<analysis::SafetyRunResult> results;
    if (state.range(0) != 0) {
      results = analysis::simulate_safety_batch(s, b, setups);
    } else {
      for (const auto& u : setups) results.push_back(analysis::simulate_safety(s, b, u));
    }
    steps = 0;
    for (const auto& r : results) steps += std::round(r.end_s / s.task.dt);
  }
  state.counters["ns_per_run_step"] = benchmark::Counter(steps * static_cast<double>(state.iterations()) * 1e-9,
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SafetyRunsBatched)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// Chapter 3 filters on the nominal CSTR: one step at the training input, measurements of the real
// plant precomputed (1024, cycled) so that only the filter is timed.
namespace {
struct CstrSteps {
  std::vector<core::Vec2> y;
  std::vector<double> u;
  CstrSteps() {
    core::Rng rng = core::make_rng(20261213, 8);
    std::vector<double> input(1024);
    for (int k = 0; k < 1024; ++k) input[static_cast<std::size_t>(k)] = plants::cstr_training_input(k);
    const auto d = plants::simulate_cstr(plants::cstr_real(), input, core::Vec2(6.4e-7, 0.25).asDiagonal(), rng);
    y = d.y;
    u = input;
  }
};
const core::Mat2 kR = core::Vec2(6.4e-7, 0.25).asDiagonal();
}  // namespace

static void BM_SvsfStep(benchmark::State& state) {   // (3.12)-(3.16)
  const CstrSteps data;
  const auto model = std::make_shared<const plants::CstrFilterModel>(plants::cstr_nominal());
  estimators::SvsfParams p;
  p.phi = {0.5, 0.5};
  p.psi = {4, 6};
  estimators::Svsf f(model, p);
  f.reset(data.y[0]);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.step(data.u[k & 1023], data.y[(k + 1) & 1023]).data());
    ++k;
  }
}
BENCHMARK(BM_SvsfStep);

static void BM_EkfStep(benchmark::State& state) {   // (3.110)-(3.111), H = I
  const CstrSteps data;
  const auto model = std::make_shared<const plants::CstrFilterModel>(plants::cstr_nominal());
  estimators::Ekf f(model, {0.49, -1e-4, 0.011}, kR, kR);
  f.reset(data.y[0], kR);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.step(data.u[k & 1023], data.y[(k + 1) & 1023]).data());
    ++k;
  }
}
BENCHMARK(BM_EkfStep);

static void BM_CombinedStep(benchmark::State& state) {   // (3.79)-(3.85); arg: window N, O(1) in N
  const CstrSteps data;
  const auto model = std::make_shared<const plants::CstrFilterModel>(plants::cstr_nominal());
  estimators::CombinedParams p;
  p.N = static_cast<int>(state.range(0));
  p.psi = {3e5, 3e5};
  estimators::CombinedFilter f(model, p, kR, kR);
  f.reset(data.y[0], kR);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.step(data.u[k & 1023], data.y[(k + 1) & 1023]).data());
    ++k;
  }
}
BENCHMARK(BM_CombinedStep)->Arg(5)->Arg(350);

static void BM_FilterCostEvaluation(benchmark::State& state) {   // one 60-min training run; 0 EKF, 1 SVSF, 2 CA
  std::vector<double> u(36001);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = plants::cstr_training_input(static_cast<long>(k));
  core::Rng rng = core::make_rng(20261213, 9);
  const auto d = plants::simulate_cstr(plants::cstr_real(), u, kR, rng);
  analysis::FilterSetting f;
  f.kind = state.range(0) == 0 ? analysis::FilterKind::kEkf
                               : (state.range(0) == 1 ? analysis::FilterKind::kSvsf : analysis::FilterKind::kCa);
  f.ekf = {0.49, -1e-4, 0.011};
  f.svsf.phi = {0.5, 0.5};
  f.svsf.psi = {4, 6};
  f.ca.N = 293;
  f.ca.psi = {3e5, 3e5};
  for (auto _ : state)
    benchmark::DoNotOptimize(analysis::filter_cost(f, d, plants::cstr_nominal(), kR, false));
}
BENCHMARK(BM_FilterCostEvaluation)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Chapter 4, Section 4.1: the three-tank model's 33 weights (r = 3, m = 2, ny = nu = 2), alpha, beta,
// P_0 of Section 4.1.3; the data cycle through a pool drawn once.
static void BM_NarxIdentifierUpdate(benchmark::State& state) {   // (4.10)-(4.15), Joseph form
  const plants::NarxShape shape{3, 2, 2, 2};
  estimators::NarxIdentifier id(shape, {0.001, 0.01, 1e10, 1.0});
  core::Rng rng = core::make_rng(4, 0);
  std::vector<Eigen::VectorXd> ps(256, Eigen::VectorXd(shape.n())), ys(256, Eigen::VectorXd(3));
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < shape.n(); ++j) ps[i](j) = core::uniform(rng, -1, 1);
    for (int j = 0; j < 3; ++j) ys[i](j) = core::uniform(rng, -1, 1);
  }
  int k = 0;
  for (auto _ : state) {
    id.update(ps[k], ys[k]);
    k = (k + 1) & 255;
    benchmark::DoNotOptimize(id.weights().data());
  }
}
BENCHMARK(BM_NarxIdentifierUpdate);

static void BM_MinLsStep(benchmark::State& state) {   // (4.24)-(4.28): SVD of the 2 x 2 L N_k
  const plants::NarxShape shape{3, 2, 2, 2};
  core::Rng rng = core::make_rng(5, 0);
  Eigen::MatrixXd Z(3, shape.n());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < shape.n(); ++j) Z(i, j) = core::uniform(rng, -1, 1);
  plants::NarxRegressor h(shape);
  h.reset(Eigen::VectorXd::Constant(3, 0.1), Eigen::VectorXd::Zero(2));
  const Eigen::MatrixXd L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  controllers::MinLsController ctrl(shape, {L, 1e-10});
  const Eigen::VectorXd z_ref = Eigen::VectorXd::Constant(2, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(ctrl.step(Z, h, z_ref).data());
}
BENCHMARK(BM_MinLsStep);

namespace {

// A three-tank predictive controller (np, nc = np - 1, the limits (4.50)) on random weights Z.
struct PredictiveSetup {
  plants::NarxShape shape{3, 2, 2, 2};
  Eigen::MatrixXd Z;
  plants::NarxRegressor h{shape};
  controllers::PredictiveController ctrl;
  Eigen::VectorXd z_ref = Eigen::VectorXd::Constant(2, 0.2);
};

// u_max = 1e-4: every input at a bound at the optimum; 1: none (an interior optimum, one factorization).
controllers::PredictiveParams three_tank_pc(int np, controllers::QpAlgorithm algorithm, double u_max = 1e-4) {
  controllers::PredictiveParams pc;
  pc.np = np;
  pc.nc = np - 1;
  pc.L = (Eigen::MatrixXd(2, 3) << 1, 0, 0, 0, 1, 0).finished();
  pc.Q_cont = pc.R_cont = Eigen::MatrixXd::Identity(2, 2);
  pc.u_min = Eigen::VectorXd::Zero(2);
  pc.u_max = Eigen::VectorXd::Constant(2, u_max);
  pc.fallback_u = Eigen::VectorXd::Zero(2);
  pc.algorithm = algorithm;
  pc.tolerance = 1e-12;
  return pc;
}

PredictiveSetup predictive_setup(int np, controllers::QpAlgorithm algorithm, double u_max = 1e-4) {
  const plants::NarxShape shape{3, 2, 2, 2};
  PredictiveSetup s{shape, Eigen::MatrixXd(3, shape.n()), plants::NarxRegressor(shape),
                    controllers::PredictiveController(shape, three_tank_pc(np, algorithm, u_max))};
  core::Rng rng = core::make_rng(6, 0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < shape.n(); ++j) s.Z(i, j) = 0.2 * core::uniform(rng, -1, 1);
  s.h.reset(Eigen::VectorXd::Constant(3, 0.1), Eigen::VectorXd::Zero(2));
  return s;
}

}  // namespace

// (4.36)-(4.42) rebuilt from Z, then the box QP (4.40)-(4.41) by ALGLIB or the active set (4); args: np (nc = np - 1), algorithm.
static void BM_PredictiveStep(benchmark::State& state) {
  auto s = predictive_setup(static_cast<int>(state.range(0)), static_cast<controllers::QpAlgorithm>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(s.ctrl.step(s.Z, s.h, s.z_ref).data());
  state.SetLabel(controllers::to_string(static_cast<controllers::QpAlgorithm>(state.range(1))));
}
BENCHMARK(BM_PredictiveStep)->ArgsProduct({{20, 60}, {0, 1, 2, 3, 4}})->Unit(benchmark::kMicrosecond);

// The same with limits that no input reaches: the solvers' work on an interior optimum (BLEIC, active set).
static void BM_PredictiveStepInterior(benchmark::State& state) {
  auto s = predictive_setup(static_cast<int>(state.range(0)), static_cast<controllers::QpAlgorithm>(state.range(1)), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(s.ctrl.step(s.Z, s.h, s.z_ref).data());
  state.SetLabel(controllers::to_string(static_cast<controllers::QpAlgorithm>(state.range(1))));
}
BENCHMARK(BM_PredictiveStepInterior)->ArgsProduct({{20, 60}, {1, 4}})->Unit(benchmark::kMicrosecond);

// np = 60 with h3 <= f_max soft (B.4)-(B.7), w = 100, f_max 0.05 below the unconstrained prediction's largest h3
// (rows bind): BLEIC on [u; nu] with the rows, or the active set with the slacks eliminated.
static void BM_PredictiveStepSoft(benchmark::State& state) {
  const auto algorithm = static_cast<controllers::QpAlgorithm>(state.range(0));
  const auto probe = predictive_setup(60, controllers::QpAlgorithm::kActiveSet, 1e-4);
  auto pc = three_tank_pc(60, algorithm, 1e-4);
  pc.F = (Eigen::MatrixXd(1, 3) << 0, 0, 1).finished();
  pc.f_max = Eigen::VectorXd::Constant(1, 1e6);
  pc.slack_weight = 100;
  PredictiveSetup loose{probe.shape, probe.Z, probe.h, controllers::PredictiveController(probe.shape, pc)};
  loose.ctrl.step(loose.Z, loose.h, loose.z_ref);
  const Eigen::VectorXd f = loose.ctrl.constraint_free() * loose.ctrl.augmented_state() +
                            loose.ctrl.constraint_forced() * loose.ctrl.solution();
  pc.f_max(0) = f.maxCoeff() - 0.05;
  PredictiveSetup s{probe.shape, probe.Z, probe.h, controllers::PredictiveController(probe.shape, pc)};
  for (auto _ : state) benchmark::DoNotOptimize(s.ctrl.step(s.Z, s.h, s.z_ref).data());
  int violated = 0;
  for (int i = 0; i < s.ctrl.slacks().size(); ++i) violated += s.ctrl.slacks()(i) > 0;
  state.SetLabel(std::string(controllers::to_string(algorithm)) + ", " + std::to_string(violated) + " of " +
                 std::to_string(s.ctrl.slacks().size()) + " rows violated");
}
BENCHMARK(BM_PredictiveStepSoft)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);

// The same QP (4.40)-(4.41) solved by Ipopt (the cross-check's solver, not the loop's), for comparison.
static void BM_PredictiveStepIpopt(benchmark::State& state) {
  auto s = predictive_setup(static_cast<int>(state.range(0)), controllers::QpAlgorithm::kBleic);
  for (auto _ : state) {
    s.ctrl.step(s.Z, s.h, s.z_ref);   // the prediction matrices, as in the loop
    const Eigen::MatrixXd& G = s.ctrl.G();
    const Eigen::VectorXd& d = s.ctrl.d();
    const int n = static_cast<int>(d.size());
    numerics::DenseNlp nlp;
    nlp.x_lower.assign(n, 0.0);
    nlp.x_upper.assign(n, 1e-4);
    nlp.x_start.assign(n, 0.0);
    nlp.objective = [&](const double* x) {
      const Eigen::Map<const Eigen::VectorXd> u(x, n);
      return 0.5 * u.dot(G * u) + d.dot(u);
    };
    nlp.gradient = [&](const double* x, double* g) {
      Eigen::Map<Eigen::VectorXd>(g, n) = G * Eigen::Map<const Eigen::VectorXd>(x, n) + d;
    };
    benchmark::DoNotOptimize(numerics::solve_with_ipopt(nlp, 1e-10).objective);
  }
}
BENCHMARK(BM_PredictiveStepIpopt)->Arg(20)->Arg(60)->Unit(benchmark::kMicrosecond);

// Algorithm 1, one fine step (4.64)-(4.70), sigma sweeping in and out of the layer.
static void BM_CmSmcStep(benchmark::State& state) {
  controllers::CmSmc c({0.5, 1, 10, 10, 20, 50});
  double sigma = 0;
  for (auto _ : state) {
    sigma = sigma > 1.0 ? -1.0 : sigma + 0.01;
    benchmark::DoNotOptimize(c.step(sigma, 3.0, 1.0, 0.01));
  }
}
BENCHMARK(BM_CmSmcStep);

// Plestan's A-SMC (Algorithm 5) and Huang's adaptation, one fine step each.
static void BM_AsmcStep(benchmark::State& state) {
  controllers::PlestanAsmc a({1, 10, 2, 100, 20, 0, 50});
  double sigma = 0;
  for (auto _ : state) {
    sigma = sigma > 2.0 ? -2.0 : sigma + 0.01;
    benchmark::DoNotOptimize(a.step(sigma, 0.01));
  }
}
BENCHMARK(BM_AsmcStep);
static void BM_HuangAsmcStep(benchmark::State& state) {
  controllers::HuangAsmc a({10, 20, 50});
  double sigma = 0;
  for (auto _ : state) {
    sigma = sigma > 2.0 ? -2.0 : sigma + 0.01;
    benchmark::DoNotOptimize(a.step(sigma, 1.0, 0.01));
  }
}
BENCHMARK(BM_HuangAsmcStep);

// Section 2.1.5: Levant (2003)'s r-sliding controller (2.128) of order Arg (r = 2, 3, 4), the nested phi.
static void BM_ArbitraryOrderStep(benchmark::State& state) {
  const int r = static_cast<int>(state.range(0));
  controllers::ArbitraryOrderSmc c(controllers::levant_2003_design(r, 20));
  std::array<double, 4> d{0.3, -0.2, 0.1, 0.05};
  for (auto _ : state) {
    d[0] = -d[0];
    benchmark::DoNotOptimize(c.step(d.data(), 1e-3));
  }
}
BENCHMARK(BM_ArbitraryOrderStep)->Arg(2)->Arg(3)->Arg(4);

// Section 2.1.1: the unit-vector law (2.17)-(2.24), n = 4 states, m = 2 inputs; Arg 1: the implicit
// form (a Newton solve for ||P2 sigma+|| each step).
static void BM_UnitVectorSmcStep(benchmark::State& state) {
  const auto d = state.range(0) ? numerics::Discretization::implicit : numerics::Discretization::explicit_euler;
  core::Rng rng = core::make_rng(7, 0);
  Eigen::MatrixXd A(4, 4), B(4, 2);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = core::uniform(rng, -1, 1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) B(i, j) = core::uniform(rng, -1, 1);
  const auto rf = controllers::regular_form(A, B);
  controllers::UnitVectorSmc c({A, B, controllers::sliding_surface_by_poles(rf, (Eigen::VectorXcd(2) << -1.0, -2.0).finished()),
                                -Eigen::MatrixXd::Identity(2, 2), 0.5, 0.2, 0, d, 1e-3});
  Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 0.3);
  for (auto _ : state) {
    x(0) = -x(0);
    benchmark::DoNotOptimize(c.step(x).data());
  }
  state.SetLabel(numerics::to_string(d));
}
BENCHMARK(BM_UnitVectorSmcStep)->Arg(0)->Arg(1);

// Section 2.1.1: integral tracking (2.44)-(2.59), n = 4, m = 2: the augmented state, (2.56), mu advanced.
static void BM_IntegralTrackingStep(benchmark::State& state) {
  core::Rng rng = core::make_rng(9, 0);
  Eigen::MatrixXd A(4, 4), B(4, 2), C(2, 4);
  for (auto* M : {&A, &B, &C})
    for (int i = 0; i < M->rows(); ++i)
      for (int j = 0; j < M->cols(); ++j) (*M)(i, j) = core::uniform(rng, -1, 1);
  controllers::IntegralTrackingSmc c({A, B, C, (Eigen::VectorXcd(4) << -1.0, -1.5, -2.0, -2.5).finished(),
                                      -Eigen::MatrixXd::Identity(2, 2), 0.5, 0.2});
  Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 0.3), w = Eigen::VectorXd::Constant(2, 0.1);
  for (auto _ : state) {
    x(0) = -x(0);
    benchmark::DoNotOptimize(c.step(x, w, 1e-4).data());
  }
}
BENCHMARK(BM_IntegralTrackingStep);

// Section 2.1.3: integral SMC (2.108)-(2.114), n = 4, m = 2, the nominal input given.
static void BM_IntegralSmcStep(benchmark::State& state) {
  core::Rng rng = core::make_rng(8, 0);
  Eigen::MatrixXd A(4, 4), B(4, 2);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = core::uniform(rng, -1, 1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) B(i, j) = core::uniform(rng, -1, 1);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 0.3);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(2, 0.1);
  controllers::IntegralSmc c({A, B, B.transpose(), -Eigen::MatrixXd::Identity(2, 2), 0.5, 0.2}, x);
  for (auto _ : state) {
    x(0) = -x(0);
    benchmark::DoNotOptimize(c.step(x, u0, 1e-4).data());
  }
}
BENCHMARK(BM_IntegralSmcStep);

// Section 2.1.2: the MIMO relay (2.89)-(2.97), m = 3, gains solved every step; Arg 1: implicit.
static void BM_MimoRelayStep(benchmark::State& state) {
  const auto d = state.range(0) ? numerics::Discretization::implicit : numerics::Discretization::explicit_euler;
  const Eigen::MatrixXd D = 0.2 * Eigen::MatrixXd::Ones(3, 3);
  controllers::MimoRelaySmc c({Eigen::MatrixXd::Identity(3, 3) * 2, D, Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(3),
                            d, 1e-3});
  Eigen::VectorXd s = Eigen::VectorXd::Constant(3, 0.3);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(3, 0.5), rho = Eigen::VectorXd::Zero(3);
  for (auto _ : state) {
    s(0) = -s(0);
    benchmark::DoNotOptimize(c.step(s, a, rho).data());
  }
  state.SetLabel(numerics::to_string(d));
}
BENCHMARK(BM_MimoRelayStep)->Arg(0)->Arg(1);

// Section 2.1.5: the super-twisting law (2.133)-(2.134), explicit Euler and the implicit one-step inclusion.
static void BM_SuperTwistingStep(benchmark::State& state) {
  const auto d = state.range(0) ? numerics::Discretization::implicit : numerics::Discretization::explicit_euler;
  controllers::SuperTwisting c({6, 4, d});
  double sigma = 0.3;
  for (auto _ : state) {
    sigma = -0.999 * sigma;
    benchmark::DoNotOptimize(c.step(sigma, 1e-3));
  }
  state.SetLabel(numerics::to_string(d));
}
BENCHMARK(BM_SuperTwistingStep)->Arg(0)->Arg(1);

// Section 2.1.6: the fast terminal law (2.138)-(2.140) with its cancelled known part, and the terminal
// chain (2.143) for r = 3 (three pow calls for the singular factors).
static void BM_FastTerminalStep(benchmark::State& state) {
  const controllers::FtsmParams p{1.5, 1.0, 0.7, 2.0, 1e-9};
  double e = 0.3, v = -0.2;
  for (auto _ : state) {
    e = -e;
    benchmark::DoNotOptimize(-controllers::ftsm_sigma_rate_known(p, e, v) - p.k * core::sgn(controllers::ftsm_sigma(p, e, v)));
  }
}
BENCHMARK(BM_FastTerminalStep);

// Section 4.2: Algorithm 1 with m = 3 inputs (4.59)-(4.64), one channel per sliding variable.
static void BM_MultiInputCmSmcStep(benchmark::State& state) {
  controllers::MultiInputCmSmc c(std::vector<controllers::CmSmcParams>(3, {0.1, 1, 10, 20, 1, 8}));
  Eigen::VectorXd sigma(3), u_star(3), sign(3);
  sigma << 0.05, -0.3, 0.2;
  u_star << 0.1, -0.2, 0.3;
  sign << 1, -1, 1;
  for (auto _ : state) {
    sigma = -sigma;
    benchmark::DoNotOptimize(c.step(sigma, u_star, sign, 1e-3)(0));
  }
}
BENCHMARK(BM_MultiInputCmSmcStep);

// Section 2.1.1: output feedback (2.60)-(2.62), n = 3, m = 1, p = 2: sigma = F y and the unit vector on it.
static void BM_OutputFeedbackStep(benchmark::State& state) {
  Eigen::MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, 0.3, -0.7, 0.2;
  const Eigen::MatrixXd B = (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished(), C = (Eigen::MatrixXd(2, 3) << 1, 1, 0, 0, 0, 1).finished();
  const auto s = controllers::design_output_surface(controllers::regular_form(A, B), C, 1.0);
  controllers::OutputFeedbackSmc c({A, B, C, s.F, -Eigen::MatrixXd::Identity(1, 1), 4, 0.5, 0.2});
  Eigen::VectorXd y = (Eigen::VectorXd(2) << 0.3, -0.1).finished();
  for (auto _ : state) {
    y(0) = -y(0);
    benchmark::DoNotOptimize(c.step(y)(0));
  }
}
BENCHMARK(BM_OutputFeedbackStep);

static void BM_TerminalChainStep(benchmark::State& state) {
  const int r = static_cast<int>(state.range(0));
  // r = 3: alpha (1.5, 1.0), beta (1.0, 0.8), gamma (0.8, 0.7); each further level a third of the way into (2.144)
  controllers::TerminalChainParams p{{1.5, 1.0}, {1.0, 0.8}, {0.8, 0.7}, 2.0, 1e-9};
  for (int j = 2; j <= r - 2; ++j) p.alpha.push_back(1.0), p.beta.push_back(0.8);
  p.gamma.resize(r - 1);
  for (int j = 0; j <= r - 2; ++j) {
    const double lo = static_cast<double>(r - j - 1) / (r - j);
    if (r > 3) p.gamma[j] = lo + (1 - lo) / 3;
  }
  std::array<double, controllers::kMaxChainOrder> y{0.3, -0.2, 0.1, 0.05, -0.02, 0.01};
  for (auto _ : state) {
    y[0] = -y[0];
    const auto s = controllers::terminal_chain(p, {y.data(), static_cast<std::size_t>(r)});
    benchmark::DoNotOptimize(-s.top_rate_known - p.k * core::sgn(s.top));
  }
}
BENCHMARK(BM_TerminalChainStep)->Arg(3)->Arg(4)->Arg(5);

// Section 2.1.7: Edwards-Shtessel (2.152)-(2.156), m = 2: unit vector, filter bank, gain law.
static void BM_EdwardsShtesselStep(benchmark::State& state) {
  controllers::EdwardsShtesselSmc c({0.2, 0.02, 0.7, 0.2, 2.0, 3.0, 2});
  Eigen::VectorXd s = Eigen::VectorXd::Constant(2, 0.3);
  for (auto _ : state) {
    s(0) = -s(0);
    benchmark::DoNotOptimize(c.step(s, 1e-4).data());
  }
}
BENCHMARK(BM_EdwardsShtesselStep);

// Section 5.1.1: Incremona et al.'s law (5.10)-(5.11), the box test and the switching function.
static void BM_IncremonaStep(benchmark::State& state) {
  const controllers::IncremonaSmc c({4.0, 1.0, 0.8, 1.2, -1, 1, -1.5, 1.5, 0});
  double s1 = 0.3;
  for (auto _ : state) {
    s1 = -s1;
    benchmark::DoNotOptimize(c.step(s1, 0.2));
  }
}
BENCHMARK(BM_IncremonaStep);

// Section 4.1.3 end to end: 5000 s of training and the 1500 s closed loop with PC np = 60 (BLEIC).
static void BM_ThreeTankExperiment(benchmark::State& state) {
  auto s = analysis::load_model_free_scenario(SMCV_SOURCE_DIR "/scenarios/three_tank.yaml");
  controllers::PredictiveParams pc;
  for (const auto& c : s.controllers)
    if (c.name == "PC np=60") pc = c.pc;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::run_predictive(s.experiment, pc).mean_e2);
}
BENCHMARK(BM_ThreeTankExperiment)->Unit(benchmark::kMillisecond)->Iterations(1);

// Section 4.2.3, one CM-SMC run: 20 min of training, 15 min of the loop at 100 fine steps per Ts.
static void BM_CstrCmSmcRun(benchmark::State& state) {
  const auto s = analysis::load_cm_smc_scenario(SMCV_SOURCE_DIR "/scenarios/cstr_cm_smc.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(analysis::run_cstr(s.experiment, analysis::CstrController::kCmSmc).mean_e2);
}
BENCHMARK(BM_CstrCmSmcRun)->Unit(benchmark::kMillisecond);


// Section 2.2: the sliding-mode observers on the DC motor (n = 3, p = 2, m = 1) and the differentiator.
namespace {

struct ObserverBenchSystem {
  Eigen::MatrixXd A = Eigen::MatrixXd(3, 3), B = Eigen::MatrixXd(3, 1), C = Eigen::MatrixXd(2, 3);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 1.0), y = Eigen::VectorXd(2);
  ObserverBenchSystem() {
    A << 0, 1, 0, 0, -10, 1, 0, -0.02, -2;
    B << 0, 0, 2;
    C << 1, 0, 0, 0, 0, 1;
    y << 0.3, -0.2;
  }
};

template <class Observer>
void observer_loop(benchmark::State& state, Observer& obs, const ObserverBenchSystem& s) {
  Eigen::VectorXd y = s.y;
  for (auto _ : state) {
    y = -y;
    benchmark::DoNotOptimize(obs.step(s.u, y, 1e-4).data());
  }
}

}  // namespace

static void BM_UtkinStep(benchmark::State& state) {
  const ObserverBenchSystem s;
  estimators::UtkinObserver obs({s.A, s.B, s.C, Eigen::VectorXcd::Constant(1, -3), 5});
  observer_loop(state, obs, s);
}
BENCHMARK(BM_UtkinStep);

static void BM_WalcottZakStep(benchmark::State& state) {
  const ObserverBenchSystem s;
  estimators::WalcottZakObserver obs({s.A, s.B, s.C, 0.5, 0.2});
  observer_loop(state, obs, s);
}
BENCHMARK(BM_WalcottZakStep);

static void BM_EdwardsSpurgeonStep(benchmark::State& state) {
  const ObserverBenchSystem s;
  Eigen::VectorXd poles(2);
  poles << -2, -3;
  estimators::EdwardsSpurgeonObserver obs({s.A, s.B, s.B, s.C, poles, Eigen::VectorXd(), 2, state.range(0) ? 1e-3 : 0.0});
  observer_loop(state, obs, s);
  state.SetLabel(state.range(0) ? "smoothed, with (2.180)" : "discontinuous (2.172)");
}
BENCHMARK(BM_EdwardsSpurgeonStep)->Arg(0)->Arg(1);

// Levant's differentiator of order n = range(0): 0 recursive explicit, 1 with Taylor terms, 2 non-recursive implicit.
static void BM_LevantDifferentiatorStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto variant = state.range(1);
  estimators::LevantDifferentiator d({n, 1, estimators::levant_2003_lambdas(),
                                      variant == 2 ? estimators::DifferentiatorForm::non_recursive : estimators::DifferentiatorForm::recursive,
                                      variant == 2 ? numerics::Discretization::implicit : numerics::Discretization::explicit_euler,
                                      variant == 1});
  d.reset(0);
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(d.step(std::sin(t), 1e-3)[0]);
  }
  state.SetLabel(variant == 0 ? "recursive, Euler" : variant == 1 ? "recursive, Taylor terms" : "non-recursive, implicit");
}
BENCHMARK(BM_LevantDifferentiatorStep)->ArgsProduct({{1, 3, 5}, {0, 1, 2}});

static void BM_BarbotStep(benchmark::State& state) {
  estimators::BarbotObserver obs({2, {40, 20}, 0.01}, [](int i, const estimators::TriangularState& z, double u) {
    return i == 0 ? 0.0 : (1 - z[0] * z[0]) * z[1] - z[0] + u;
  });
  double t = 0;
  for (auto _ : state) {
    t += 1e-4;
    benchmark::DoNotOptimize(obs.step(2 * std::cos(t), 0.5, 1e-4)[0]);
  }
}
BENCHMARK(BM_BarbotStep);

// The differentiator as the observer of an input-affine plant (2.189)-(2.193), n = range(0) = 2 or 3: the
// differentiator's step and Newton's inverse of Phi from the previous estimate (one or two iterations).
template <int n>
static void input_affine_observer_loop(benchmark::State& state) {
  const analysis::OutputChain<n> plant;
  std::array<double, n + 3> p{};
  if constexpr (n == 3) p = {6, 11, 6, 0.1, 0.3, 0.4};
  else p = {2, 3, 0.2, 0.4, 0.5};
  estimators::InputAffineObserver<n, analysis::OutputChain<n>, std::array<double, n + 3>> obs(plant, p, 50);
  obs.reset(0, {});
  double t = 0;
  for (auto _ : state) {
    t += 1e-3;
    benchmark::DoNotOptimize(obs.step(0.5 * std::sin(t) + 0.25 * std::sin(0.5 * t), 1e-3)[0]);
  }
}
static void BM_InputAffineObserverStep(benchmark::State& state) {
  if (state.range(0) == 2) input_affine_observer_loop<2>(state);
  else input_affine_observer_loop<3>(state);
}
BENCHMARK(BM_InputAffineObserverStep)->Arg(2)->Arg(3);

BENCHMARK_MAIN();
