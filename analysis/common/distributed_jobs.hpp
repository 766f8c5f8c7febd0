#pragma once
// Independent jobs of a study (tune's (training model, filter) optimizations) over this process's
// threads, or under mpirun / srun over the ranks: rank 0 hands out chunks of `threads` job indices
// (mpi_session's dynamic scheduling), ranks 1 .. N-1 compute each chunk with their threads, and every
// rank receives every result. A job's result must depend on its index alone (its own seed), so the
// results are those of a single process.
#include <functional>
#include <string>
#include <vector>

namespace smcv::analysis {

// job(i) for i = 0 .. n - 1 as text without newlines (JSON), in index order, on every rank.
std::vector<std::string> run_jobs(int n, int threads, const std::function<std::string(int)>& job);

}  // namespace smcv::analysis
