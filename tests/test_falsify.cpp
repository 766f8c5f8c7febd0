// Falsification on Proposition 16's A -> B move and Proposition 21's safety scenario: the search finds the violation of a
// broken controller variant (bounds claimed for the scenario, runs simulated with an oversized gain),
// none on the thesis scenario, and its numbers beside random sampling are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/studies/constrained_smc/falsify.hpp"
#include "analysis/studies/hrc_safety/falsify.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {

analysis::Scenario atob() { return analysis::load_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml"); }

// The simulated controller's gain is sized for `f` times the disturbance bound Psi_M the bounds are
// claimed for (the runs only): at f = 14 its sampled switching overshoots the velocity limit (5.151)
// by more than one sampling step's tolerance (at f = 10 by less: "holds within tolerance").
analysis::Scenario oversized_gain(double f) {
  analysis::Scenario s = atob();
  for (auto& j : s.joints) j.Psi_M *= f;
  return s;
}

void print(const char* what, const analysis::Falsification& f) {
  std::printf("%s [%s]: search %d sims, least robust %.4g (%s), first violation %d; random %d sims, least robust %.4g, first violation %d\n",
              what, f.algorithm.c_str(), f.search.simulations, f.search.worst.value, f.search.worst.property.c_str(),
              f.search.first_violation, f.monte_carlo.simulations, f.monte_carlo.worst.value, f.monte_carlo.first_violation);
}

}  // namespace

TEST(Falsify, FindsTheBrokenVariantAndNothingOnTheThesisScenario) {
  const auto claimed = atob();
  const auto bounds = analysis::compute_bounds(analysis::campaign_view(claimed));
  const analysis::SearchOptions o{30, 16, "esch", false};
  std::printf("seed %llu, budget %d\n", o.seed, o.budget);
  const auto thesis = analysis::falsify(bounds, claimed, o);
  print("thesis", thesis);
  EXPECT_EQ(thesis.search.first_violation, -1);
  EXPECT_EQ(thesis.monte_carlo.first_violation, -1);
  EXPECT_EQ(thesis.search.simulations, 30);
  EXPECT_GT(thesis.search.worst.value, 0);
  EXPECT_LT(thesis.search.worst.value, 0.05) << "the constraint (5.62) is nearly active: its robustness is small";
  const auto broken = analysis::falsify(bounds, oversized_gain(14), o);
  print("Psi_M x 14 in the controller", broken);
  EXPECT_EQ(broken.search.worst.property, "constraints -l_c2 <= q' <= l_c1 (5.62)");
  EXPECT_GT(broken.search.first_violation, 0);
  EXPECT_LT(broken.search.worst.value, 0);
  EXPECT_EQ(broken.search.simulations, broken.search.first_violation) << "the search stops at its first violation";
}

TEST(Falsify, RefusesAnEmptyBudgetAndAnUnknownAlgorithm) {
  const auto s = atob();
  const auto bounds = analysis::compute_bounds(analysis::campaign_view(s));
  EXPECT_THROW(analysis::falsify(bounds, s, {0, 1, "esch", false}), core::InvalidParameter);
  EXPECT_THROW(analysis::falsify(bounds, s, {5, 1, "simplex", false}), core::InvalidParameter);
}

TEST(Falsify, TheUnitCubeSpansTheCampaignBox) {
  const auto c = analysis::campaign_view(atob());
  const auto lo = analysis::setup_at(c, {0, 0, 0, 0, 0, 0, 0}), hi = analysis::setup_at(c, {1, 1, 1, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(lo.payload_kg, c.payload_range[0]);
  EXPECT_DOUBLE_EQ(hi.payload_kg, c.payload_range[1]);
  EXPECT_DOUBLE_EQ(hi.truth.fs, c.fs_range[1]);
  EXPECT_NEAR(hi.q0(0) - lo.q0(0), 2 * c.q_halfwidth(0), 1e-12);
  EXPECT_GT(c.q_halfwidth(0), 0);
}

// Section 5.2: the search over the campaign box and a pursuing obstacle finds nothing
// on Proposition 21's scenario and beats as many random runs there; with the stop zone below (5.228)
// (the report's negative control, b = 0.4 m) it finds the violation at once, as random runs do.
TEST(Falsify, SafetyFindsTheUndersizedStopZoneAndNothingOnProposition21) {
  const auto s = analysis::campaign_view(analysis::load_safety_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop21_safety.yaml"));
  const auto bounds = analysis::compute_safety_bounds(s);
  const analysis::SearchOptions o{16, 21, "esch", false};
  const auto ok = analysis::falsify_safety(bounds, s, o, false);
  std::printf("prop21: search %.4g (%s), random %.4g\n", ok.search.worst.value, ok.search.worst.property.c_str(), ok.monte_carlo.worst.value);
  EXPECT_EQ(ok.search.first_violation, -1);
  EXPECT_EQ(ok.monte_carlo.first_violation, -1);
  EXPECT_GT(ok.search.worst.value, 0) << "(5.264), met with equality at rest, must not set the robustness";
  EXPECT_LE(ok.search.worst.value, ok.monte_carlo.worst.value);
  const auto small = analysis::with_stop_zone_size(s, s.safety.negative_control_b);
  const auto small_bounds = analysis::compute_safety_bounds(small);
  ASSERT_FALSE(small_bounds.theorem.b_sufficient);
  const auto broken = analysis::falsify_safety(small_bounds, small, o, true);
  std::printf("b = %.3g m: search first violation %d (%.4g, %s), random %d\n", small.safety.b, broken.search.first_violation,
              broken.search.worst.value, broken.search.worst.property.c_str(), broken.monte_carlo.first_violation);
  EXPECT_GT(broken.search.first_violation, 0);
  EXPECT_LT(broken.search.worst.value, 0);
  // Without the negative-control reading the same runs verify nothing and are never counterexamples.
  const auto strict = analysis::falsify_safety(small_bounds, small, {2, 21, "esch", false}, false);
  EXPECT_EQ(strict.search.first_violation, -1);
  EXPECT_FALSE(std::isfinite(strict.search.worst.value));
}
