#include "analysis/common/distributed_jobs.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/mpi_session.hpp"
#include "analysis/common/parallel_errors.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

std::vector<std::string> run_jobs(int n, int threads, const std::function<std::string(int)>& job) {
  std::vector<std::string> results(static_cast<std::size_t>(n));
  auto compute = [&](const std::vector<int>& indices) {   // this process's threads, `results` by index
    ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) num_threads(threads)
    for (std::size_t k = 0; k < indices.size(); ++k)
      errors.run([&] { results[static_cast<std::size_t>(indices[k])] = job(indices[k]); });
    errors.rethrow();
  };
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  if (mpi_size() < 2) {
    compute(all);
    return results;
  }
  // Lines "index text": a worker's chunk back to rank 0, then all of them to every rank.
  auto lines_of = [&](const std::vector<int>& indices) {
    std::vector<std::string> lines;
    for (int i : indices) lines.push_back(fmt::format("{} {}", i, results[static_cast<std::size_t>(i)]));
    return fmt::format("{}", fmt::join(lines, "\n"));
  };
  auto read_lines = [&](const std::string& block) {
    std::istringstream in(block);
    for (std::string line; std::getline(in, line);) {
      const auto space = line.find(' ');
      const int i = std::stoi(line.substr(0, space));
      if (i < 0 || i >= n) throw core::InvalidParameter(fmt::format("MPI: job {} outside 0 .. {}", i, n - 1));
      results[static_cast<std::size_t>(i)] = line.substr(space + 1);
    }
  };
  std::string everything;
  if (mpi_rank() == 0) {
    mpi_coordinate(all, std::max(1, threads), read_lines);
    everything = lines_of(all);
  } else {
    mpi_work([&](const std::vector<int>& indices) {
      compute(indices);
      return lines_of(indices);
    });
  }
  mpi_broadcast(everything);
  read_lines(everything);
  return results;
}

}  // namespace smcv::analysis
