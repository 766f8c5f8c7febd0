// Control-loop cost of the constrained SMC (issue 2 names). Setup stays out of the timed loops;
// inputs vary per iteration and results go through DoNotOptimize.
#include <benchmark/benchmark.h>

#include "analysis/campaign.hpp"
#include "analysis/robot_bounds.hpp"
#include "analysis/robot_simulation.hpp"
#include "controllers/csmc.hpp"
#include "controllers/robot_csmc.hpp"
#include "proofs_check/csmc_bounds.hpp"

using namespace smcv;

namespace {
const std::string kAtoB = std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml";
}

static void BM_CsmcJointStep(benchmark::State& state) {   // Algorithm 3, one joint
  controllers::Csmc c(controllers::CsmcParams{});
  double er = 0.5, yd = 0.1;
  for (auto _ : state) {
    er = er > 0.001 ? er * 0.999 : 0.5;
    yd = -yd;
    benchmark::DoNotOptimize(c.step({er, yd, {0.5, 0.5}, {0.2, 0.2}}));
  }
}
BENCHMARK(BM_CsmcJointStep);

static void BM_RobotClosedLoopStep(benchmark::State& state) {   // both joints, (5.152), dynamics, Euler
  const plants::TwoLinkParams p;
  controllers::RobotCsmc ctrl({controllers::CsmcParams{}, controllers::CsmcParams{}},
                              controllers::QuadraticBound{}, p);
  core::Vec2 q(0.4627, -0.8957), qd(0, 0);
  const core::Vec2 w(2.9474, -1.0947);
  const double dt = 1e-4;
  for (auto _ : state) {
    const core::Vec2 tau = ctrl.step(q, qd, w);
    const core::Vec2 qdd = plants::acceleration(p, q, qd, tau, 0.0);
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
  proofs_check::JointProblem pr;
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

BENCHMARK_MAIN();
