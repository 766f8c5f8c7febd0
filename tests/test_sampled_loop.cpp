// The sampled-data simulator (analysis/common/sampled_loop.hpp) and the lane scheduler
// (analysis/common/lanes.hpp): the integration rules against closed forms, the zero-order hold, the
// order of a step's phases, the horizon and the events, and every run of a batch handed out once.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <xsimd/xsimd.hpp>

#include "analysis/common/lanes.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "core/types.hpp"
#include "plants/two_link_robot.hpp"

namespace smcv::analysis {
namespace {

// x' = -x over one interval h: Euler gives (1 - h) x, RK4 the degree-4 Taylor polynomial of e^-h.
TEST(SampledLoop, EulerAndRk4MatchTheirClosedForms) {
  const auto field = [](const core::Vec2& y) -> core::Vec2 { return -y; };
  const core::Vec2 x0(1.0, -2.0);
  for (double h : {0.5, 0.1, 1e-3}) {
    const core::Vec2 e = euler_step(x0, field(x0), h);
    EXPECT_EQ(e(0), (1 - h) * x0(0));   // x + h f(x), nothing else
    EXPECT_EQ(e(1), x0(1) + h * -x0(1));
    const core::Vec2 r = rk4_step(x0, field(x0), h, field);
    const double taylor = 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24;
    EXPECT_NEAR(r(0), taylor * x0(0), 1e-15);
    EXPECT_NEAR(r(1), taylor * x0(1), 1e-15);
    // Fourth order: the error to e^-h is the Taylor remainder, below h^5 / 120.
    EXPECT_LE(std::abs(r(0) - std::exp(-h) * x0(0)), std::pow(h, 5) / 120 * std::abs(x0(0)));
    EXPECT_EQ(hold_step(x0, field(x0), h, Integration::kEuler, field), e);
    EXPECT_EQ(hold_step(x0, field(x0), h, Integration::kRk4, field), r);
  }
}

// The robot's state as a vector: x + h (q', q'') advances q by h q' and q' by h q''.
TEST(SampledLoop, TheRobotStateIsAVector) {
  const plants::RobotState x{{0.1, -0.2}, {1.0, 2.0}};
  const plants::RobotState k{{3.0, 4.0}, {-5.0, 6.0}};
  const plants::RobotState y = euler_step(x, k, 0.5);
  EXPECT_EQ(y.q, core::Vec2(0.1 + 0.5 * 3.0, -0.2 + 0.5 * 4.0));
  EXPECT_EQ(y.qd, core::Vec2(1.0 + 0.5 * -5.0, 2.0 + 0.5 * 6.0));
}

// A controller u = -x sampled every dt and held: x' = u is constant over each interval, so RK4 of the
// held field gives (1 - dt) x per interval (to rounding: dt/6 (k + 2k + 2k + k)). A field that re-reads the controller inside the
// interval (no hold) integrates x' = -x instead, and the check tells the two apart.
TEST(SampledLoop, TheInputIsHeldOverTheInterval) {
  const double dt = 0.1;
  auto run = [&](bool held) {
    core::Vec2 x(1.0, 0.0);
    double t = 0;
    auto control = [](long, double, const core::Vec2& y) -> Sample<double, core::Vec2> { return {-y(0), {-y(0), 0}}; };
    auto field = [held](const core::Vec2& y, double u) -> core::Vec2 { return {held ? u : -y(0), 0}; };
    const LoopEnd end = run_sampled(x, t, {dt, Integration::kRk4, 10}, control, field,
                                    [](long, double, const core::Vec2&, const Sample<double, core::Vec2>&) {},
                                    [](long, double, const core::Vec2&) { return false; });
    EXPECT_EQ(end.intervals, 10);
    EXPECT_FALSE(end.by_event);
    return x(0);
  };
  double expected = 1;
  for (int k = 0; k < 10; ++k) expected = expected + dt * -expected;
  EXPECT_NEAR(run(true), expected, 1e-15);
  EXPECT_GT(std::abs(run(false) - expected), 1e-3);   // the broken variant: no hold
}

// Each instant: control, then observe, then (unless at the horizon) the interval and the event at the
// new instant; time accumulates dt; the horizon's instant is sampled and observed, not integrated; an
// event ends the run at its instant without sampling it.
TEST(SampledLoop, PhasesComeInOrderAndTheRunEndsAtTheHorizonOrAnEvent) {
  for (long stop_at : {-1L, 3L}) {
    std::vector<std::pair<char, long>> log;   // phase, instant
    core::Vec2 x(0.0, 0.0);
    double t = 0;
    auto control = [&](long k, double, const core::Vec2&) -> Sample<double, core::Vec2> {
      log.emplace_back('c', k);
      return {1.0, {1.0, 0.0}};
    };
    auto field = [](const core::Vec2&, double u) -> core::Vec2 { return {u, 0.0}; };
    auto observe = [&](long k, double, const core::Vec2&, const Sample<double, core::Vec2>& s) {
      EXPECT_EQ(s.input, 1.0);
      log.emplace_back('o', k);
    };
    auto event = [&](long k, double, const core::Vec2&) {
      log.emplace_back('e', k);
      return k == stop_at;
    };
    const LoopEnd end = run_sampled(x, t, {0.25, Integration::kEuler, 5}, control, field, observe, event);
    double expected_t = 0;
    if (stop_at < 0) {
      EXPECT_EQ(end.intervals, 5);
      EXPECT_FALSE(end.by_event);
      EXPECT_EQ(log, (std::vector<std::pair<char, long>>{{'c', 0}, {'o', 0}, {'e', 1}, {'c', 1}, {'o', 1}, {'e', 2},
                                                         {'c', 2}, {'o', 2}, {'e', 3}, {'c', 3}, {'o', 3}, {'e', 4},
                                                         {'c', 4}, {'o', 4}, {'e', 5}, {'c', 5}, {'o', 5}}));
      for (int k = 0; k < 5; ++k) expected_t += 0.25;
    } else {
      EXPECT_EQ(end.intervals, 3);
      EXPECT_TRUE(end.by_event);
      EXPECT_EQ(log, (std::vector<std::pair<char, long>>{{'c', 0}, {'o', 0}, {'e', 1}, {'c', 1}, {'o', 1}, {'e', 2},
                                                         {'c', 2}, {'o', 2}, {'e', 3}}));
      for (int k = 0; k < 3; ++k) expected_t += 0.25;
    }
    EXPECT_EQ(t, expected_t);
    EXPECT_EQ(x(0), expected_t);   // x' = 1 integrated over the intervals taken
  }
}

struct Book {
  int moves = 0;
};

// Ten runs over four lanes, each lane's run ending after a number of steps of its own; run 5 ends at
// once (start returns false). Every run starts exactly once, in order, on a fresh book; a lane goes
// idle only when no run is left.
TEST(LaneScheduler, HandsOutEveryRunOnceInOrder) {
  constexpr std::size_t N = 4;
  lanes::LaneScheduler<N, Book> scheduler(10);
  std::vector<std::size_t> started, finished;
  std::array<int, N> left{};
  std::array<bool, N> idle{};
  auto start = [&](std::size_t i, std::size_t run) {
    EXPECT_EQ(scheduler.book(i).moves, 0);   // reset for the new run
    started.push_back(run);
    if (run == 5) {
      finished.push_back(run);
      return false;
    }
    left[i] = 1 + static_cast<int>((run * 7) % 5);
    return true;
  };
  auto go_idle = [&](std::size_t i) { idle[i] = true; };
  scheduler.fill(start, go_idle);
  for (int step = 0; step < 100; ++step)
    for (std::size_t i = 0; i < N; ++i) {
      if (!scheduler.busy(i)) continue;
      EXPECT_FALSE(idle[i]);
      ++scheduler.book(i).moves;
      if (--left[i] > 0) continue;
      finished.push_back(scheduler.run(i));
      scheduler.refill(i, start, go_idle);
    }
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, started);
  for (std::size_t i = 0; i < N; ++i) EXPECT_TRUE(idle[i] && !scheduler.busy(i));
}

// The lanes with an event, as bits and in lane order.
TEST(LaneScheduler, ForEachLaneVisitsTheSetLanes) {
  using B = xsimd::batch<double>;
  constexpr std::size_t N = B::size;
  alignas(64) std::array<double, N> v{};
  for (std::size_t i = 0; i < N; ++i) v[i] = i % 2 == 0 ? 1.0 : -1.0;
  const auto mask = B::load_aligned(v.data()) > B(0.0);
  std::vector<std::size_t> seen;
  lanes::for_each_lane(mask, [&](std::size_t i) { seen.push_back(i); });
  std::vector<std::size_t> even;
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < N; i += 2) even.push_back(i), bits |= std::uint64_t{1} << i;
  EXPECT_EQ(seen, even);
  EXPECT_EQ(lanes::lane_bits(mask), bits);
  seen.clear();
  lanes::for_each_lane(B(0.0) > B(1.0), [&](std::size_t i) { seen.push_back(i); });
  EXPECT_TRUE(seen.empty());
}

}  // namespace
}  // namespace smcv::analysis
