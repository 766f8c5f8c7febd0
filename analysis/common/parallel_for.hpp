#pragma once
// body(i) for every i in [0, n) on `threads` threads, each taking the next index (dynamic scheduling);
// the first exception is kept (ParallelErrors) and rethrown once every thread has joined. Results that
// body writes to slot i do not depend on the thread count.
#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "analysis/common/parallel_errors.hpp"

namespace smcv::analysis {

// Starts `threads` - 1 threads that wait until all are up, then joins them: a process that cannot run
// that many at once (a thread limit, no memory for their stacks) gets std::runtime_error (exit 3) naming
// the count and the system's reason before any work, where libgomp would abort inside a parallel region.
inline void require_threads(int threads) {
  std::atomic<bool> go{false};
  std::vector<std::thread> pool;
  std::string failure;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back([&go] { while (!go.load()) std::this_thread::yield(); });
    } catch (const std::system_error& e) {
      failure = e.what();
      break;
    }
  }
  go = true;
  for (auto& t : pool) t.join();
  if (!failure.empty())
    throw std::runtime_error("cannot start " + std::to_string(threads) + " worker threads (" +
                             std::to_string(pool.size() + 1) + " ran): " + failure + "; lower --threads");
}

template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body) {
  std::atomic<std::size_t> next{0};
  ParallelErrors errors;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) errors.run([&] { body(i); });
  };
  std::vector<std::thread> pool;
  std::string failure;   // a thread that could not start: the others finish the work, then it is reported
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < n && failure.empty(); ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error& e) {
      failure = e.what();
    }
  }
  worker();
  for (auto& t : pool) t.join();
  errors.rethrow();
  if (!failure.empty()) throw std::runtime_error("cannot start worker thread " + std::to_string(pool.size() + 1) + ": " + failure);
}

}  // namespace smcv::analysis
