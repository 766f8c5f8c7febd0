#pragma once
// body(i) for every i in [0, n) on `threads` threads, each taking the next index (dynamic scheduling);
// the first exception is kept (ParallelErrors) and rethrown once every thread has joined. Results that
// body writes to slot i do not depend on the thread count.
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "analysis/common/parallel_errors.hpp"

namespace smcv::analysis {

template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body) {
  std::atomic<std::size_t> next{0};
  ParallelErrors errors;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) errors.run([&] { body(i); });
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  errors.rethrow();
}

}  // namespace smcv::analysis
