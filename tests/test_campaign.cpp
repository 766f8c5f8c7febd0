// Robot campaigns on the A -> B task: no bound violation in 32 runs (payload 0-100 kg, fv 0-0.4,
// fs 0-0.8, initial angles perturbed by up to 0.5 deg); results independent of threads; an
// interrupted campaign resumes to the same summary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "analysis/studies/constrained_smc/campaign.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {
analysis::Scenario atob() {
  return analysis::load_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml");
}
}  // namespace

TEST(Campaign, AtoBHasNoBoundViolationIn32Runs) {
  analysis::CampaignOptions o;
  o.runs = 32;
  o.threads = 2;
  o.seed = 16;
  o.progress = false;
  const auto summary = analysis::run_campaign(atob(), o);
  std::printf("seed %llu: %s\n", o.seed, summary.dump().c_str());
  EXPECT_EQ(summary["runs"], 32);
  EXPECT_EQ(summary["bound_violations"], 0);
  EXPECT_EQ(summary["assumption_violations"], 0);
  EXPECT_EQ(summary["passed"], 32);
}

TEST(Campaign, SerialAndParallelGiveIdenticalSummaries) {
  analysis::Scenario s = atob();
  s.run_to_tf = false;
  analysis::CampaignOptions o;
  o.runs = 6;
  o.progress = false;
  o.threads = 1;
  const auto serial = analysis::run_campaign(s, o);
  o.threads = 2;
  EXPECT_EQ(serial, analysis::run_campaign(s, o));
}

TEST(Campaign, ResumeKeepsFinishedRunsAndShardsCoverTheCampaign) {
  analysis::Scenario s = atob();
  s.run_to_tf = false;
  const std::string dir = std::string(::testing::TempDir()) + "smcv_resume";
  std::filesystem::remove_all(dir);
  analysis::CampaignOptions o;
  o.runs = 3;
  o.progress = false;
  o.out_dir = dir;
  analysis::run_campaign(s, o);   // "interrupted" after 3 of 6 runs
  o.runs = 6;
  o.resume = true;
  const auto resumed = analysis::run_campaign(s, o);
  std::ifstream f(dir + "/runs.jsonl");
  int lines = 0;
  for (std::string l; std::getline(f, l);) ++lines;
  EXPECT_EQ(lines, 6);
  analysis::CampaignOptions fresh;
  fresh.runs = 6;
  fresh.progress = false;
  EXPECT_EQ(resumed, analysis::run_campaign(s, fresh));
  fresh.shard_count = 2;
  fresh.shard_index = 1;
  EXPECT_EQ(analysis::run_campaign(s, fresh)["runs"], 3);
}

// An exception inside a parallel run reaches the caller (it used to end the program in
// std::terminate): bad input found inside run 5 is still an InvalidParameter, exit 2.
TEST(Campaign, AnExceptionInsideAParallelRunReachesTheCaller) {
  analysis::CampaignOptions o;
  o.runs = 8;
  o.threads = 2;
  o.progress = false;
  auto run_one = [](int index) -> nlohmann::json {
    if (index == 5) throw core::InvalidParameter("run 5: bad draw");
    return {{"index", index}, {"passed", true}, {"assumptions_hold", true}, {"verdicts", nlohmann::json::array()}};
  };
  EXPECT_THROW(analysis::run_lines(o, run_one), core::InvalidParameter);
  o.runs = 5;   // without run 5 every line comes back
  EXPECT_EQ(analysis::run_lines(o, run_one).size(), 5u);
}
