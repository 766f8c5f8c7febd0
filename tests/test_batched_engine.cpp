// The batched engine against the scalar simulate() on seeded campaign runs of the three
// Section 5.1 robot scenarios: identical verdicts and reach events, margins and times within the
// stated tolerance; results independent of how the runs are split; a lane mix-up is caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "core/errors.hpp"
#include "tests/batch_fallback.hpp"

using namespace smcv;

namespace {

constexpr unsigned long long kSeed = 16;

analysis::Scenario campaign(const char* file) {
  return analysis::campaign_view(analysis::load_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/" + file));
}

std::vector<analysis::RunSetup> draws(const analysis::Scenario& c, int n) {
  std::vector<analysis::RunSetup> u;
  for (int i = 0; i < n; ++i) u.push_back(analysis::draw_run(c, kSeed, i));
  return u;
}

// How far two engines' results of the same runs are apart.
struct Difference {
  int outcomes = 0, reach_events = 0, moves = 0;
  double margin = 0;   // max over runs and verdicts of |margin_a - margin_b| / (tolerance of the verdict)
  double time = 0;     // max |time of the worst margin_a - _b| [s]
  double psi = 0;      // max relative difference of max |Psi_j|
  double tau = 0;      // max relative difference of max |tau_j|
};

Difference compare(const std::vector<analysis::RunResult>& a, const std::vector<analysis::RunResult>& b, double dt) {
  Difference d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d.moves += a[i].segments.size() != b[i].segments.size();
    for (std::size_t k = 0; k < std::min(a[i].segments.size(), b[i].segments.size()); ++k)
      d.reach_events += std::abs(a[i].segments[k].reached_at_s - b[i].segments[k].reached_at_s) > dt / 2;
    for (std::size_t k = 0; k < a[i].verdicts.size(); ++k) {
      const auto &x = a[i].verdicts[k], &y = b[i].verdicts[k];
      d.outcomes += x.outcome != y.outcome;
      d.margin = std::max(d.margin, std::abs(x.margin - y.margin) / x.tolerance);
      d.time = std::max(d.time, std::abs(x.time_of_worst - y.time_of_worst));
    }
    for (int j = 0; j < 2; ++j) {
      d.psi = std::max(d.psi, std::abs(a[i].max_abs_psi(j) - b[i].max_abs_psi(j)) / a[i].max_abs_psi(j));
      d.tau = std::max(d.tau, std::abs(a[i].max_abs_tau(j) - b[i].max_abs_tau(j)) / a[i].max_abs_tau(j));
    }
  }
  return d;
}

}  // namespace

// The stated tolerance (docs/cli.md, the batched engine): xsimd's sin, cos and pow differ from glibc's by a few
// ulp (measured: sin, cos 1, pow 2 on [1e-12, 3], 7 near 1e-12), cos(q1 + q2) comes from the addition
// theorem, every other operation rounds as in the scalar code (-ffp-contract=off). Inside the boundary
// layers the loop is Lipschitz with a per-step factor 1 + dt L, so a relative difference of ~1e-15
// per step grows to at most ~1e-15 (1 + dt L)^n: every margin must agree within 1e-6 of its verdict's
// a-priori tolerance (the change one sampling interval can make, so 1e-6 of a step's change), verdicts
// and reach events exactly; a worst margin's time may differ only where two samples tie to that precision.
TEST(BatchedEngine, AgreesWithTheScalarEngineOn256SeededRunsOfEachRobotScenario) {
  const auto isas = analysis::available_batch_isas();
  if (smcv_test::checked_scalar_fallback(campaign("prop16_A_to_B.yaml"))) return;
  std::printf("seed %llu; best kernel %s, %d lanes\n", kSeed, isas.front().name, isas.front().lanes);
  for (const char* file : {"prop16_A_to_B.yaml", "prop17_B_to_C.yaml", "pick_and_place.yaml"}) {
    analysis::Scenario c = campaign(file);
    c.run_to_tf = false;   // every move until er_M is reached and held: all of the events, a quarter of the steps
    const auto bounds = analysis::compute_bounds(c);
    const auto setups = draws(c, 256);
    std::vector<analysis::RunResult> scalar;
    for (const auto& u : setups) scalar.push_back(analysis::simulate(c, bounds, u));
    for (const auto& isa : isas) {   // every kernel this machine runs
      const Difference d = compare(scalar, analysis::simulate_batch(c, bounds, setups, isa.name), c.dt);
      std::printf("%s, %s: outcomes differing %d, reach events %d, moves %d, max |d margin| / tolerance %.3g, "
                  "max |d time of worst| %.3g s, max relative d |Psi| %.3g, d |tau| %.3g\n",
                  file, isa.name, d.outcomes, d.reach_events, d.moves, d.margin, d.time, d.psi, d.tau);
      EXPECT_EQ(d.outcomes, 0) << file << " " << isa.name;
      EXPECT_EQ(d.moves, 0) << file << " " << isa.name;
      EXPECT_EQ(d.reach_events, 0) << file << " " << isa.name;
      EXPECT_LT(d.margin, 1e-6) << file << " " << isa.name;
      EXPECT_LT(d.psi, 1e-9) << file << " " << isa.name;
      EXPECT_LT(d.tau, 1e-9) << file << " " << isa.name;
    }
  }
}

// The broken variant: results handed to the wrong runs (a lane mix-up) are far outside the tolerance.
TEST(BatchedEngine, TheComparisonCatchesResultsOfTheWrongRuns) {
  analysis::Scenario c = campaign("prop16_A_to_B.yaml");
  if (smcv_test::checked_scalar_fallback(c)) return;
  c.run_to_tf = false;
  const auto bounds = analysis::compute_bounds(c);
  auto setups = draws(c, 16);
  std::vector<analysis::RunResult> scalar;
  for (const auto& u : setups) scalar.push_back(analysis::simulate(c, bounds, u));
  std::rotate(setups.begin(), setups.begin() + 1, setups.end());
  const Difference d = compare(scalar, analysis::simulate_batch(c, bounds, setups), c.dt);
  std::printf("rotated by one run: max |d margin| / tolerance %.3g, max relative d |Psi| %.3g\n", d.margin, d.psi);
  EXPECT_GT(d.margin, 1e-6);
  EXPECT_GT(d.psi, 1e-9);
}

// A run's result depends on its setup alone: any split of the runs into batches (so any thread count or
// shard) gives the same numbers to the last bit.
TEST(BatchedEngine, ResultsDoNotDependOnHowTheRunsAreSplit) {
  analysis::Scenario c = campaign("pick_and_place.yaml");
  if (smcv_test::checked_scalar_fallback(c)) return;
  c.run_to_tf = false;
  const auto bounds = analysis::compute_bounds(c);
  const auto setups = draws(c, 23);
  const auto all = analysis::simulate_batch(c, bounds, setups);
  for (std::size_t cut : {1u, 5u, 11u}) {
    auto head = analysis::simulate_batch(c, bounds, std::span(setups).first(cut));
    const auto tail = analysis::simulate_batch(c, bounds, std::span(setups).subspan(cut));
    head.insert(head.end(), tail.begin(), tail.end());
    for (std::size_t i = 0; i < setups.size(); ++i) {
      for (std::size_t k = 0; k < all[i].verdicts.size(); ++k) {
        EXPECT_EQ(all[i].verdicts[k].margin, head[i].verdicts[k].margin) << "cut " << cut << " run " << i;
        EXPECT_EQ(all[i].verdicts[k].time_of_worst, head[i].verdicts[k].time_of_worst);
      }
      EXPECT_EQ(all[i].max_abs_psi, head[i].max_abs_psi);
    }
  }
}

TEST(BatchedEngine, RefusesWhatItDoesNotRun) {
  analysis::Scenario c = campaign("prop16_A_to_B.yaml");
  const auto bounds = analysis::compute_bounds(c);
  auto setups = draws(c, 2);
  setups[1].disturbance = {core::Vec2(0.1, 0.1)};
  setups[1].disturbance_hold_s = 1;
  EXPECT_THROW(analysis::simulate_batch(c, bounds, setups), core::InvalidParameter);
  c.integration = analysis::Integration::kRk4;
  EXPECT_FALSE(analysis::batch_supports(c));
  EXPECT_THROW(analysis::simulate_batch(c, bounds, std::span(setups).first(1)), core::InvalidParameter);
}
