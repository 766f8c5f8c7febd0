// smcverify bench's timing (analysis/common/step_timing.hpp): Google Benchmark's medians and spreads
// per step, and the allocations per step counted by the executable's operator new
// (analysis/cli/count_allocations.hpp, included here as an executable would). Timings are not
// asserted (speed is measured in benchmarks); what is asserted is what a wrong implementation breaks:
// every step timed, times per step of work, allocations counted exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "analysis/cli/count_allocations.hpp"
#include "analysis/common/step_timing.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {

volatile double g_sink = 0;

}  // namespace

// A step that makes two std::vector allocations per call is counted as two per call, and as one half
// per step when a call is four steps of work; a step without any allocation counts zero. Broken: the
// allocating step must never count zero.
TEST(StepTiming, AllocationsPerStepAreCountedExactly) {
  auto allocating = [] {
    std::vector<double> a(8, 1.0), b(16, 2.0);
    g_sink = a[3] + b[5];
  };
  auto quiet = [] { g_sink = g_sink * 0.5 + 1.0; };
  const auto t = analysis::time_steps({{"allocating", "two vectors", allocating, 1},
                                       {"allocating, 4 steps a call", "two vectors", allocating, 4},
                                       {"quiet", "arithmetic", quiet, 1}},
                                      2, 0.01);
  ASSERT_EQ(t.size(), 3u);
  for (const auto& s : t) {
    EXPECT_TRUE(std::isfinite(s.median_ns) && s.median_ns > 0) << s.name;
    EXPECT_GE(s.stddev_ns, 0) << s.name;
    EXPECT_EQ(s.repetitions, 2) << s.name;
  }
#if defined(__SANITIZE_ADDRESS__)
  for (const auto& s : t) EXPECT_EQ(s.allocations, -1) << s.name;   // not counted under ASan
#else
  EXPECT_EQ(t[0].allocations, 2);
  EXPECT_EQ(t[1].allocations, 0.5);
  EXPECT_EQ(t[2].allocations, 0);
#endif
}

TEST(StepTiming, RepetitionsAndTimeOutsideTheirRangesAreRefused) {
  const std::vector<analysis::TimedStep> one{{"quiet", "arithmetic", [] { g_sink = g_sink + 1; }, 1}};
  EXPECT_THROW(analysis::time_steps(one, 0, 0.01), core::InvalidParameter);
  EXPECT_THROW(analysis::time_steps(one, 101, 0.01), core::InvalidParameter);
  EXPECT_THROW(analysis::time_steps(one, 2, 0), core::InvalidParameter);
  EXPECT_THROW(analysis::time_steps(one, 2, 61), core::InvalidParameter);
}
