// The batched safety engine (Section 5.2) against simulate_safety() on seeded campaign runs of
// Proposition 21, with the tolerance of tests/test_batched_engine.cpp; a broken variant (another
// run's results) is caught. Label regression: 256 scalar safety runs are too slow for the sanitizer build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/hrc_safety/safety_batched.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"
#include "tests/batch_fallback.hpp"

using namespace smcv;

namespace {

analysis::SafetyScenario prop21() {
  return analysis::campaign_view(
      analysis::load_safety_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop21_safety.yaml"));
}

std::vector<analysis::SafetyRunSetup> draws(const analysis::SafetyScenario& s, int n) {
  std::vector<analysis::SafetyRunSetup> u;
  for (int i = 0; i < n; ++i) u.push_back(analysis::draw_safety_run(s, 21, i));
  return u;
}

struct Difference {
  int outcomes = 0, events = 0, contacts = 0, path = 0, ends = 0;
  double margin = 0;   // max |margin_a - margin_b| / the verdict's tolerance
  double speed = 0;    // max |worst collision speed_a - _b| [m/s]
  double tau = 0;      // max relative difference of the largest |tau_j|
  double times = 0;    // max difference of the events' times and the longest stay [s]
  double values = 0;   // max difference of the events' points [rad, m], contact points and path [m]
};

Difference compare(const std::vector<analysis::SafetyRunResult>& a, const std::vector<analysis::SafetyRunResult>& b,
                   double dt) {
  Difference d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < a[i].verdicts.size(); ++k) {
      const auto &x = a[i].verdicts[k], &y = b[i].verdicts[k];
      d.outcomes += x.outcome != y.outcome;
      if (x.tolerance > 0) d.margin = std::max(d.margin, std::abs(x.margin - y.margin) / x.tolerance);
    }
    d.events += a[i].events.size() != b[i].events.size();
    d.contacts += a[i].collided != b[i].collided || a[i].contact_points.size() != b[i].contact_points.size();
    d.path += a[i].obstacle_path.size() != b[i].obstacle_path.size();
    if (a[i].events.size() == b[i].events.size())
      for (std::size_t k = 0; k < a[i].events.size(); ++k) {
        const auto &x = a[i].events[k], &y = b[i].events[k];
        d.events += x.entry != y.entry;
        d.times = std::max(d.times, std::abs(x.t - y.t));
        d.values = std::max({d.values, (x.q - y.q).norm(), (x.p_oc - y.p_oc).norm()});
      }
    if (a[i].contact_points.size() == b[i].contact_points.size())
      for (std::size_t k = 0; k < a[i].contact_points.size(); ++k)
        d.values = std::max(d.values, (a[i].contact_points[k] - b[i].contact_points[k]).norm());
    if (a[i].obstacle_path.size() == b[i].obstacle_path.size())
      for (std::size_t k = 0; k < a[i].obstacle_path.size(); ++k)
        d.values = std::max(d.values, (a[i].obstacle_path[k] - b[i].obstacle_path[k]).norm());
    d.times = std::max(d.times, std::abs(a[i].longest_stay_s - b[i].longest_stay_s));
    d.ends += std::abs(a[i].end_s - b[i].end_s) > dt / 2 || (a[i].reached_at_s < 0) != (b[i].reached_at_s < 0);
    d.speed = std::max(d.speed, std::abs(a[i].worst_collision_speed - b[i].worst_collision_speed));
    for (int j = 0; j < 2; ++j)
      d.tau = std::max(d.tau, std::abs(a[i].max_abs_tau(j) - b[i].max_abs_tau(j)) / a[i].max_abs_tau(j));
  }
  return d;
}

}  // namespace

// Section 5.2: the safety engine against simulate_safety() on 256 seeded campaign runs of Proposition 21
// (every obstacle kind of the campaign: pursuit, random way-points, along a link), with the same
// tolerance as the robot's; stop-zone entries, contacts and the obstacle's path agree exactly.
TEST(BatchedEngine, SafetyAgreesWithTheScalarEngineOn256SeededRuns) {
  const auto isas = analysis::available_batch_isas();
  const auto s = prop21();
  if (smcv_test::checked_scalar_fallback(s.task)) return;
  const auto bounds = analysis::compute_safety_bounds(s);
  const auto setups = draws(s, 256);
  std::vector<analysis::SafetyRunResult> scalar;
  for (const auto& u : setups) scalar.push_back(analysis::simulate_safety(s, bounds, u));
  int collisions = 0, entries = 0;
  for (const auto& r : scalar) collisions += r.collided, entries += static_cast<int>(r.events.size());
  std::printf("seed 21: 256 runs, %d with a contact, %d stop-zone entries and exits\n", collisions, entries);
  EXPECT_GT(collisions, 0);   // the comparison covers contacts and stops
  EXPECT_GT(entries, 0);
  for (const auto& isa : isas) {
    const Difference d = compare(scalar, analysis::simulate_safety_batch(s, bounds, setups, isa.name), s.task.dt);
    std::printf("%s: outcomes differing %d, runs whose stop events / contacts / path / end differ %d / %d / %d / %d, "
                "max |d margin| / tolerance %.3g, max |d collision speed| %.3g m/s\n",
                isa.name, d.outcomes, d.events, d.contacts, d.path, d.ends, d.margin, d.speed);
    EXPECT_EQ(d.outcomes, 0) << isa.name;
    EXPECT_EQ(d.events, 0) << isa.name;
    EXPECT_EQ(d.contacts, 0) << isa.name;
    EXPECT_EQ(d.path, 0) << isa.name;
    EXPECT_EQ(d.ends, 0) << isa.name;
    EXPECT_LT(d.margin, 1e-6) << isa.name;
    EXPECT_LT(d.speed, 1e-9) << isa.name;
    EXPECT_LT(d.tau, 1e-9) << isa.name;
    // Every event at the same step (times within dt / 2), its points within the engines' rounding grown
    // along the run (the margins' rule above: 1e-6 of one step's change, dt q'_M ~ 1e-6 rad here).
    std::printf("%s: max |d event time| %.3g s, max |d point| %.3g\n", isa.name, d.times, d.values);
    EXPECT_LT(d.times, s.task.dt / 2) << isa.name;
    EXPECT_LT(d.values, 1e-9) << isa.name;
  }
}

// The broken variant: each run given the next run's results is far outside the tolerance; and any
// split of the runs gives the same numbers to the last bit.
TEST(BatchedEngine, SafetyComparisonCatchesTheWrongRunsAndSplitsAgree) {
  const auto s = prop21();
  if (smcv_test::checked_scalar_fallback(s.task)) return;
  const auto bounds = analysis::compute_safety_bounds(s);
  auto setups = draws(s, 12);
  std::vector<analysis::SafetyRunResult> scalar;
  for (const auto& u : setups) scalar.push_back(analysis::simulate_safety(s, bounds, u));
  const auto all = analysis::simulate_safety_batch(s, bounds, setups);
  auto head = analysis::simulate_safety_batch(s, bounds, std::span(setups).first(5));
  const auto tail = analysis::simulate_safety_batch(s, bounds, std::span(setups).subspan(5));
  head.insert(head.end(), tail.begin(), tail.end());
  for (std::size_t i = 0; i < setups.size(); ++i)
    for (std::size_t k = 0; k < all[i].verdicts.size(); ++k)
      EXPECT_EQ(all[i].verdicts[k].margin, head[i].verdicts[k].margin) << "run " << i;
  std::rotate(setups.begin(), setups.begin() + 1, setups.end());
  const Difference d = compare(scalar, analysis::simulate_safety_batch(s, bounds, setups), s.task.dt);
  std::printf("rotated by one run: outcomes differing %d, max |d margin| / tolerance %.3g\n", d.outcomes, d.margin);
  EXPECT_GT(d.margin, 1e-6);
}
