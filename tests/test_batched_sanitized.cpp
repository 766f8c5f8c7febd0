// The batched engines on a few runs with every kernel this machine runs, small enough for the
// sanitizer build (ASan + UBSan see the kernels' lane access, refills and events): A -> B and
// Proposition 21 against the scalar engines (the 256-run comparisons are test_batched_engine.cpp and
// test_batched_safety.cpp), and a wrong-run variant that must differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/hrc_safety/safety_batched.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"
#include "tests/batch_fallback.hpp"

using namespace smcv;

namespace {

// max over runs and verdicts of |margin_a - margin_b| / tolerance, and the count of differing outcomes.
template <class Result>
std::pair<double, int> difference(const std::vector<Result>& a, const std::vector<Result>& b) {
  double margin = 0;
  int outcomes = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].verdicts.size(); ++k) {
      const auto &x = a[i].verdicts[k], &y = b[i].verdicts[k];
      outcomes += x.outcome != y.outcome;
      if (x.tolerance > 0) margin = std::max(margin, std::abs(x.margin - y.margin) / x.tolerance);
    }
  return {margin, outcomes};
}

}  // namespace

TEST(BatchedSanitized, RobotAndSafetyKernelsAgreeWithTheScalarEnginesOnAFewRuns) {
  const auto isas = analysis::available_batch_isas();
  analysis::Scenario c = analysis::campaign_view(
      analysis::load_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/pick_and_place.yaml"));
  if (smcv_test::checked_scalar_fallback(c)) return;
  c.run_to_tf = false;
  const auto bounds = analysis::compute_bounds(c);
  std::vector<analysis::RunSetup> setups;
  for (int i = 0; i < 11; ++i) setups.push_back(analysis::draw_run(c, 16, i));   // not a multiple of the lanes
  std::vector<analysis::RunResult> scalar;
  for (const auto& u : setups) scalar.push_back(analysis::simulate(c, bounds, u));

  const auto s = analysis::campaign_view(
      analysis::load_safety_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop21_safety.yaml"));
  const auto sb = analysis::compute_safety_bounds(s);
  std::vector<analysis::SafetyRunSetup> safety_setups;
  for (int i = 0; i < 5; ++i) safety_setups.push_back(analysis::draw_safety_run(s, 21, i));
  std::vector<analysis::SafetyRunResult> safety_scalar;
  for (const auto& u : safety_setups) safety_scalar.push_back(analysis::simulate_safety(s, sb, u));

  for (const auto& isa : isas) {
    const auto [m, o] = difference(scalar, analysis::simulate_batch(c, bounds, setups, isa.name));
    const auto [sm, so] = difference(safety_scalar, analysis::simulate_safety_batch(s, sb, safety_setups, isa.name));
    std::printf("%s: pick_and_place 11 runs %d outcomes differ, max |d margin| / tolerance %.3g; prop21 5 runs %d, %.3g\n",
                isa.name, o, m, so, sm);
    EXPECT_EQ(o, 0) << isa.name;
    EXPECT_LT(m, 1e-6) << isa.name;
    EXPECT_EQ(so, 0) << isa.name;
    EXPECT_LT(sm, 1e-6) << isa.name;
  }
  std::rotate(setups.begin(), setups.begin() + 1, setups.end());   // the broken variant: the next run's results
  EXPECT_GT(difference(scalar, analysis::simulate_batch(c, bounds, setups)).first, 1e-6);
}
