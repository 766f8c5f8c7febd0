// Falsification and interval reachability of the SISO family on
// scenarios/siso_constrained.yaml: reach proves the constraint (5.31)-(5.32) for its horizon and every
// seeded campaign run and the falsification's least robust run lie in the computed reachable sets
// (containment, as CORA checks it); the undersized-gain variant fails with a located box and a concrete
// trajectory, and falsification finds its violation while none on the scenario itself.
#include <gtest/gtest.h>

#include <cstdio>

#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/falsify.hpp"
#include "analysis/studies/siso_csmc/report.hpp"

using namespace smcv;

namespace {

analysis::SisoScenario example() {
  return analysis::load_siso_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/siso_constrained.yaml");
}

struct Trajectory {
  std::vector<double> er, ydot;
};

// Runs whose states at each covering step must lie in the paving; returns those that do not.
int outside(const analysis::SisoScenario& s, const analysis::SisoChecks& c, const proofs_check::PlantBounds& plant,
            long long steps, const std::vector<Trajectory>& runs) {
  analysis::SisoScenario enclosed = s;
  enclosed.plant = plant;
  std::vector<bool> escaped(runs.size(), false);
  long long checked = 0;
  analysis::reach(enclosed, c.constraint, {steps, 2, false, [&](long long k, const analysis::Paving& p) {
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (!p.contains(runs[i].er[k], runs[i].ydot[k])) escaped[i] = true;
    ++checked;
  }});
  EXPECT_GT(checked, 1);
  return static_cast<int>(std::count(escaped.begin(), escaped.end(), true));
}

}  // namespace

TEST(Reach, ContainsEverySampledAndSearchedRun) {
  auto s = example();
  const auto c = analysis::siso_checks(s);
  const long long steps = 200;
  std::printf("seed %llu, 32 campaign runs and the least robust of a 16-run search, first %lld steps\n", s.seed, steps);
  std::vector<Trajectory> runs;
  for (int k = 0; k < 32; ++k) {
    const auto x = analysis::draw_siso_run(s, s.seed, k);
    const auto r = analysis::simulate_siso(s, c, x.start, x.disturbance, true);
    runs.push_back({r.er, r.ydot});
  }
  const auto f = analysis::falsify_siso(c, s, {16, s.seed, "esch", false});
  const auto at = analysis::siso_setup_at(s, f.search.at);
  const auto searched = analysis::simulate_siso(s, c, at.start, at.disturbance, true);
  runs.push_back({searched.er, searched.ydot});
  EXPECT_EQ(outside(s, c, s.plant, steps, runs), 0);
  // Broken: sets computed for a fifth of the disturbance the runs see must miss some of them.
  proofs_check::PlantBounds narrow = s.plant;
  narrow.Psi_M *= 0.2;
  narrow.Gamma_m = narrow.Gamma_M = 0.5 * (s.plant.Gamma_m + s.plant.Gamma_M);
  const int missed = outside(s, c, narrow, steps, runs);
  std::printf("sets for |Psi| <= %.3g, Gamma = %.3g miss %d of %zu runs\n", narrow.Psi_M, narrow.Gamma_m, missed, runs.size());
  EXPECT_GT(missed, 0);
}

TEST(Reach, ProvesTheConstraintOverTheScenariosHorizon) {
  const auto s = example();
  const auto c = analysis::siso_checks(s);
  const auto r = analysis::reach(s, c.constraint, {s.reach_steps, 2, false, nullptr});
  std::printf("proved %d for %lld of %lld steps, %lld boxes, margin >= %.4g (tolerance %.3g), %.3g s\n", r.proved, r.steps_proved,
              r.steps, r.boxes, r.lower_bound_margin, r.tolerance, r.seconds);
  EXPECT_TRUE(r.proved);
  EXPECT_EQ(r.steps_proved, s.reach_steps);
  EXPECT_GE(r.lower_bound_margin, -r.tolerance);
  EXPECT_EQ(static_cast<long long>(r.step_margins.size()), s.reach_steps + 1);
  // The certified lower bound is below what the sampled runs reached on the same steps.
  double sampled = 1e300;
  for (int k = 0; k < 16; ++k) {
    const auto x = analysis::draw_siso_run(s, s.seed, k);
    const auto run = analysis::simulate_siso(s, c, x.start, x.disturbance, true);
    for (long long t = 0; t <= s.reach_steps; ++t) sampled = std::min(sampled, s.bound.value(run.er[t]) - std::abs(run.ydot[t]));
  }
  std::printf("least sampled margin %.4g >= certified %.4g\n", sampled, r.lower_bound_margin);
  EXPECT_LE(r.lower_bound_margin, sampled);
}

TEST(Reach, UndersizedGainFailsWithALocatedBoxAndAViolatingTrajectory) {
  const auto s = example();
  const auto c = analysis::siso_checks(s);
  const auto weak = analysis::undersized_gain(s, analysis::kUndersizedGain);
  const auto r = analysis::reach(weak, c.constraint, {s.reach_steps, 2, false, nullptr});
  std::printf("gains / %g: fails at step %lld in er [%.5g, %.5g], y' [%.5g, %.5g], margin >= %.4g; counterexample %d at step %lld (%s)\n",
              analysis::kUndersizedGain, r.failed_step, r.failed_box.er.lower(), r.failed_box.er.upper(), r.failed_box.ydot.lower(),
              r.failed_box.ydot.upper(), r.failed_margin, r.counterexample, r.counterexample_step, r.counterexample_source.c_str());
  EXPECT_FALSE(r.proved);
  EXPECT_EQ(r.failure, "constraint");
  EXPECT_GT(r.failed_step, 0);
  EXPECT_LT(r.failed_margin, -r.tolerance);
  EXPECT_EQ(r.steps_proved, r.failed_step - 1);
  ASSERT_TRUE(r.counterexample);
  EXPECT_GE(r.counterexample_step, r.failed_step) << "a real violation cannot come before the enclosure's first failure";
  // The concrete trajectory, replayed by the campaign's simulator against the claims, exceeds the constraint.
  const auto replay = analysis::simulate_siso(weak, c, r.counterexample_start, r.counterexample_disturbance);
  EXPECT_TRUE(replay.assumptions_hold);
  EXPECT_EQ(replay.verdicts[0].outcome, core::Outcome::kViolated);
}

TEST(Falsify, FindsTheUndersizedGainAndNothingOnTheScenario) {
  const auto s = example();
  const auto c = analysis::siso_checks(s);
  const analysis::SearchOptions o{32, s.seed, "esch", false};
  const auto ok = analysis::falsify_siso(c, s, o);
  const auto weak = analysis::falsify_siso(c, analysis::undersized_gain(s, analysis::kUndersizedGain), o);
  std::printf("scenario: search %.4g, random %.4g; undersized gain: search first violation %d, random %d\n", ok.search.worst.value,
              ok.monte_carlo.worst.value, weak.search.first_violation, weak.monte_carlo.first_violation);
  EXPECT_EQ(ok.search.first_violation, -1);
  EXPECT_EQ(ok.monte_carlo.first_violation, -1);
  EXPECT_GT(ok.search.worst.value, 0);
  EXPECT_GT(weak.search.first_violation, 0);
  EXPECT_LT(weak.search.worst.value, 0);
  EXPECT_GT(weak.monte_carlo.first_violation, 0);
  std::printf("its least robust claim: %s\n", weak.search.worst.property.c_str());
}
