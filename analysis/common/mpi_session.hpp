#pragma once
// Campaigns across machines: under `mpirun -n N smcverify verify ...` (or Slurm's
// srun) rank 0 coordinates the campaign of campaign_runner's run_lines (its directory, resume, the
// lines in index order, the summary) and hands out chunks of run indices on request (dynamic
// scheduling); ranks 1 .. N-1 compute them with their own threads and send the lines back. A rank
// that dies loses at most the chunk it holds; rank 0 has written every line it received, so
// --resume completes the campaign. Without MPI at build time, or without a launcher, the session
// is a single process and nothing changes.
#include <functional>
#include <string>
#include <vector>

namespace smcv::analysis {

// Initializes MPI when the process was started by an MPI launcher (OpenMPI's mpirun or Slurm's srun
// set the environment); finalizes at destruction. One per process, in main().
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

int mpi_rank();   // 0 without MPI
int mpi_size();   // 1 without MPI

// Ends every rank of the job with `code` (a rank that fails must not leave rank 0 waiting); a no-op
// without MPI.
void mpi_abort(int code);

// Thrown on ranks 1 .. N-1 once the campaign's chunks are done: the command ends there, silently
// (rank 0 writes the outputs); main() catches it and exits 0.
struct MpiWorkerFinished {};

// Rank 0: hands out `todo` in chunks of `chunk` indices to the other ranks as they ask, and passes
// every returned block of JSON lines (one per run, '\n'-separated) to `on_lines` as it arrives.
void mpi_coordinate(const std::vector<int>& todo, int chunk, const std::function<void(const std::string&)>& on_lines);

// Ranks 1 .. N-1: asks rank 0 for chunks, runs each with `run_chunk` (the JSON lines of its runs),
// sends them back, until rank 0 has none left.
void mpi_work(const std::function<std::string(const std::vector<int>&)>& run_chunk);

// Every rank: rank 0's `text` replaces the others' (a no-op in a single process).
void mpi_broadcast(std::string& text);

}  // namespace smcv::analysis
