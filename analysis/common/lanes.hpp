#pragma once
// SIMD lanes of runs (included by the batched kernels' translation units only, compiled per instruction
// set with -ffp-contract=off): one lane per simulated run, lane access for the rare per-run events, the
// masked Worst monitor, and the lane scheduler that hands the runs of a batch to the lanes.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <limits>

#include <xsimd/xsimd.hpp>

#include "analysis/common/monitor.hpp"

namespace smcv::analysis::lanes {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <class Arch>
struct Types {
  using B = xsimd::batch<double, Arch>;
  using M = xsimd::batch_bool<double, Arch>;
  static constexpr std::size_t N = B::size;
};

// Lane i of v set to x (events only: a run starting or a move ending).
template <class B>
void set_lane(B& v, std::size_t i, double x) {
  alignas(64) std::array<double, B::size> a;
  v.store_aligned(a.data());
  a[i] = x;
  v = B::load_aligned(a.data());
}
template <class B>
double lane(const B& v, std::size_t i) {
  alignas(64) std::array<double, B::size> a;
  v.store_aligned(a.data());
  return a[i];
}

// Worst (monitor.hpp) over lanes: the masked lanes take the update. The tolerance at the worst margin
// is kept as an index the kernel gives its tolerances (-1: none yet).
template <class B, class M>
struct WorstLanes {
  B margin = B(kInf), time = B(0.0), tolerance = B(-1.0), slack = B(kInf), ratio = B(-kInf);
  B seen = B(0.0), meaningful = B(1.0);
  void update(const M& mask, const B& bound, const B& value, const B& t, const B& tol_index, const B& tol_value,
              const B& tol_meaningful) {
    if (!xsimd::any(mask)) return;   // before t0 + tau1 or tf, most steps skip most monitors
    const B m = bound - value;
    seen = xsimd::select(mask, B(1.0), seen);
    const M better = mask & (m < margin);
    margin = xsimd::select(better, m, margin);
    time = xsimd::select(better, t, time);
    tolerance = xsimd::select(better, tol_index, tolerance);
    const B s = m + tol_value;
    slack = xsimd::select(mask & (s < slack), s, slack);
    meaningful = xsimd::select(mask, xsimd::min(meaningful, tol_meaningful), meaningful);
    const B r = value / bound;
    ratio = xsimd::select(mask & (bound > B(0.0)) & (r > ratio), r, ratio);
  }
  void reset(std::size_t i) {
    set_lane(margin, i, kInf), set_lane(time, i, 0.0), set_lane(tolerance, i, -1.0), set_lane(slack, i, kInf);
    set_lane(ratio, i, -kInf), set_lane(seen, i, 0.0), set_lane(meaningful, i, 1.0);
  }
  // Lane i as a Worst; `tolerance_of(index)` is the Tolerance an index stands for.
  template <class Lookup>
  Worst worst(std::size_t i, Lookup tolerance_of) const {
    Worst w;
    w.margin = lane(margin, i), w.time = lane(time, i), w.seen = lane(seen, i) != 0.0;
    w.slack = lane(slack, i), w.meaningful = lane(meaningful, i) != 0.0;
    const double r = lane(ratio, i);
    w.ratio = r == -kInf ? std::numeric_limits<double>::quiet_NaN() : r;
    const auto k = static_cast<int>(lane(tolerance, i));
    if (k >= 0) w.tolerance = tolerance_of(k);
    return w;
  }
};

// The lanes set in `mask`, as bits (lane i is bit i).
template <class M>
std::uint64_t lane_bits(const M& mask) {
  std::array<bool, M::size> set;
  mask.store_unaligned(set.data());
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < M::size; ++i) bits |= std::uint64_t{set[i]} << i;
  return bits;
}

// f(i) for every lane i set in `mask`, in lane order.
template <class M, class F>
void for_each_lane(const M& mask, F&& f) {
  if (!xsimd::any(mask)) return;   // most steps: no lane has an event
  for (std::uint64_t bits = lane_bits(mask); bits != 0; bits &= bits - 1)
    f(static_cast<std::size_t>(std::countr_zero(bits)));
}

// Which run each of N lanes holds. Runs 0, 1, ... are handed out in order; a lane whose run has ended
// takes the next one, and goes idle once none is left. Each busy lane carries its run's bookkeeping
// `Book` (events, partial results), reset when it takes a run. A run's result depends on its setup
// alone, not on its lane or on the other runs in the batch.
template <std::size_t N, class Book>
class LaneScheduler {
 public:
  explicit LaneScheduler(std::size_t runs) : runs_(runs) { run_.fill(kIdle); }

  // Lane i takes the next run: start(i, run) loads it and returns whether it is under way (false: the
  // run ended at once and its result is final, so the lane takes the following one). With no run
  // left, idle(i).
  template <class Start, class Idle>
  void refill(std::size_t i, Start&& start, Idle&& idle) {
    while (next_ < runs_) {
      run_[i] = next_++;
      book_[i] = Book{};
      if (start(i, run_[i])) return;
    }
    run_[i] = kIdle;
    idle(i);
  }
  // Every lane takes its first run.
  template <class Start, class Idle>
  void fill(Start&& start, Idle&& idle) {
    for (std::size_t i = 0; i < N; ++i) refill(i, start, idle);
  }

  bool busy(std::size_t i) const { return run_[i] != kIdle; }
  std::size_t run(std::size_t i) const { return run_[i]; }
  Book& book(std::size_t i) { return book_[i]; }

 private:
  static constexpr std::size_t kIdle = std::numeric_limits<std::size_t>::max();
  std::size_t runs_, next_ = 0;
  std::array<std::size_t, N> run_;
  std::array<Book, N> book_{};
};

}  // namespace smcv::analysis::lanes
