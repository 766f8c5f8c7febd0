// smcverify design on Proposition 16's move (scenarios/prop16_design.yaml: Table 5.3's gains as the
// search's centre, a 5000 N m torque limit the thesis does not state): the torque every run asks for
// is monitored by both engines and a run over the limit verifies nothing; the design's certified tf
// is below that of Table 5.3's gains and its campaign confirms it, while Table 5.3's gains are caught
// by the limit and a design claiming too short a tf is caught by its campaign.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/robot_design.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "controllers/constrained_smc/robot_csmc.hpp"
#include "core/errors.hpp"

using namespace smcv;
namespace fs = std::filesystem;

namespace {

const std::string kDesign = std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_design.yaml";
const std::string kProp16 = std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml";

analysis::CampaignOptions runs(int n, unsigned long long seed) {
  analysis::CampaignOptions o;
  o.runs = n, o.threads = 2, o.seed = seed, o.progress = false;
  return o;
}

}  // namespace

// The largest torque of a run is at least that of its first step, computed here by the controller
// itself from the run's start (the law from rest, (5.152)); a limit just below the run's largest
// torque makes the run fail its assumptions, one just above it leaves the verdicts as without a limit.
TEST(TorqueLimit, TheRunsLargestTorqueIsMonitoredAndALimitBelowItVerifiesNothing) {
  analysis::Scenario s = analysis::load_scenario(kProp16);
  ASSERT_FALSE(std::isfinite(s.tau_max(0)));   // the thesis's robot has no limit
  const analysis::ScenarioBounds b = analysis::compute_bounds(s);
  const analysis::RunSetup u = analysis::nominal_setup(s);
  controllers::RobotCsmc ctrl(s.joints, s.bound, s.robot);
  const core::Vec2 first = ctrl.step(u.q0, u.qd0, s.waypoints[1].q, plants::joint_trig(u.q0));
  const analysis::RunResult free = analysis::simulate(s, b, u);
  ASSERT_TRUE(free.passed());
  for (int j = 0; j < 2; ++j) EXPECT_GE(free.max_abs_tau(j), std::abs(first(j)));
  std::printf("Table 5.3's gains: first-step torque %.6g / %.6g N m, largest %.6g / %.6g N m\n", first(0), first(1),
              free.max_abs_tau(0), free.max_abs_tau(1));
  s.tau_max = free.max_abs_tau * (1 + 1e-9);
  const analysis::RunResult above = analysis::simulate(s, b, u);
  EXPECT_TRUE(above.passed());
  s.tau_max(1) = free.max_abs_tau(1) * (1 - 1e-9);
  const analysis::RunResult below = analysis::simulate(s, b, u);
  EXPECT_FALSE(below.assumptions_hold);
  EXPECT_NE(below.verdicts[0].detail.find("|tau_2| reached"), std::string::npos) << below.verdicts[0].detail;
  EXPECT_EQ(below.verdicts[0].detail.find("|tau_1|"), std::string::npos) << below.verdicts[0].detail;
}

// Without a limit there is nothing to keep the gains finite: design refuses the scenario.
TEST(RobotDesign, RefusesAScenarioWithoutATorqueLimit) {
  const analysis::Scenario s = analysis::load_scenario(kProp16);
  analysis::DesignOptions o;
  o.budget = 4;
  try {
    analysis::design_robot(s, o);
    FAIL() << "design without robot.tau_max_Nm";
  } catch (const core::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("robot.tau_max_Nm"), std::string::npos) << e.what();
  }
}

// The design: a certified tf below Table 5.3's (34.6 s on the campaign's box; Table 5.3's gains ask
// for about 8040 N m at the first step, so under the 5000 N m limit they are infeasible and their own
// campaign verifies nothing), confirmed by its campaign, written as a scenario that reads back to the
// same gains and the same certified tf. The same design claiming a tf ten times too short is caught
// by its campaign (er_M is reached after the claimed tf in every run).
TEST(RobotDesign, FindsASmallerCertifiedTfThatItsCampaignConfirmsAndCatchesAClaimTooShort) {
  const analysis::Scenario s = analysis::load_scenario(kDesign);
  analysis::DesignOptions o;
  o.budget = 60, o.seed = 16, o.confirm_runs = 16;
  std::printf("design seed %llu, budget %d\n", o.seed, o.budget);
  const analysis::RobotDesign r = analysis::design_robot(s, o);
  ASSERT_TRUE(r.search.found);
  EXPECT_FALSE(std::isfinite(r.search.start_objective));   // Table 5.3's gains exceed the limit
  EXPECT_EQ(analysis::design_json(s.name, o, r.search)["start_feasible"], false);
  const double thesis_tf = analysis::design_objective(r.start_bounds, "tf");
  EXPECT_GT(thesis_tf, 34.0);
  EXPECT_LT(r.search.best_objective, thesis_tf);
  EXPECT_EQ(analysis::design_objective(r.best_bounds, "tf"), r.search.best_objective);
  EXPECT_EQ(r.search.confirmation["passed"], true);
  std::printf("certified tf: Table 5.3's %.6g s, designed %.6g s\n", thesis_tf, r.search.best_objective);

  const nlohmann::json thesis_gains = analysis::run_campaign(s, runs(8, 16));
  EXPECT_EQ(thesis_gains["passed"], false);
  EXPECT_EQ(thesis_gains["assumption_violations"], 8);

  const fs::path out = fs::path(::testing::TempDir()) / "smcv_robot_designed.yaml";
  std::ofstream(out) << analysis::scenario_with(kDesign, {r.best[0], r.best[1]});
  const analysis::Scenario back = analysis::load_scenario(out.string());
  EXPECT_EQ(back.joints[0].mu_r, r.best[0].mu_r);
  EXPECT_EQ(back.joints[1].beta, r.best[1].beta);
  EXPECT_EQ(analysis::design_objective(analysis::compute_bounds(analysis::campaign_view(back)), "tf"), r.search.best_objective);

  const analysis::Scenario c = analysis::campaign_view(back);
  analysis::ScenarioBounds claimed = analysis::compute_bounds(c);
  for (auto& seg : claimed.segments)
    for (auto& j : seg.joints) j.tf.hi /= 10, j.tf.value /= 10;
  const nlohmann::json caught = analysis::run_campaign(c, claimed, runs(8, 16));
  EXPECT_EQ(caught["passed"], false);
  EXPECT_GT(caught["bound_violations"].get<int>(), 0);
}
