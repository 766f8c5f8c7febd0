// The full training of Section 3.5.1 at Table 3.2's evaluation counts (label `slow`, minutes):
// Theorem 5 on every training model; the time is printed (speed is for benchmarks, not asserted).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "analysis/studies/cstr_filters/filter_tuning.hpp"

using namespace smcv;

TEST(FilterStudyFull, FullBudgetTrainingAndTest) {
  const auto s = analysis::load_cstr_study(std::string(SMCV_SOURCE_DIR) + "/scenarios/cstr_filters.yaml");
  std::printf("training seed %llu, test seed %llu\n", s.training_seed, s.test_seed);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = analysis::run_study(s, 0, 2, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("training %.1f s, training + test %.1f s\n", r.total_training_s, seconds);
  for (const auto& ca : r.training) {
    if (ca.kind != analysis::FilterKind::kCa) continue;
    for (const auto& rf : r.training)
      if (rf.kind == analysis::FilterKind::kRf && rf.training == ca.training) {
        EXPECT_LE(ca.J, rf.J);   // Theorem 5
      }
    EXPECT_EQ(ca.evaluations, s.budget.at("CA"));
  }
  for (const auto& t : r.training) EXPECT_TRUE(std::isfinite(t.J));
}
