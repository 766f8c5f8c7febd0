#include "analysis/common/mpi_session.hpp"

#include <algorithm>
#include <cstdlib>

#ifdef SMCV_HAVE_MPI
#include <mpi.h>
#endif

namespace smcv::analysis {

namespace {

bool g_active = false;

// OpenMPI's mpirun, MPICH's hydra and Slurm's srun (PMI, PMIx) announce the job in the environment.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#ifdef SMCV_HAVE_MPI
constexpr int kTagLines = 1;   // worker -> 0: the lines of its last chunk (empty: the first request)
constexpr int kTagChunk = 2;   // 0 -> worker: run indices (none: stop)
#endif

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
#ifdef SMCV_HAVE_MPI
  if (launched_by_mpi()) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    g_active = true;
  }
#else
  (void)argc, (void)argv;
#endif
}

MpiSession::~MpiSession() {
#ifdef SMCV_HAVE_MPI
  if (g_active) MPI_Finalize();
#endif
}

int mpi_rank() {
  int r = 0;
#ifdef SMCV_HAVE_MPI
  if (g_active) MPI_Comm_rank(MPI_COMM_WORLD, &r);
#endif
  return r;
}

int mpi_size() {
  int n = 1;
#ifdef SMCV_HAVE_MPI
  if (g_active) MPI_Comm_size(MPI_COMM_WORLD, &n);
#endif
  return n;
}

void mpi_abort(int code) {
#ifdef SMCV_HAVE_MPI
  if (g_active && mpi_size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

void mpi_coordinate(const std::vector<int>& todo, int chunk, const std::function<void(const std::string&)>& on_lines) {
#ifdef SMCV_HAVE_MPI
  std::size_t next = 0;
  int working = mpi_size() - 1;
  while (working > 0) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, kTagLines, MPI_COMM_WORLD, &status);
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    std::string lines(static_cast<std::size_t>(bytes), '\0');
    MPI_Recv(lines.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kTagLines, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!lines.empty()) on_lines(lines);
    const std::size_t n = std::min(todo.size() - next, static_cast<std::size_t>(chunk));
    MPI_Send(todo.data() + next, static_cast<int>(n), MPI_INT, status.MPI_SOURCE, kTagChunk, MPI_COMM_WORLD);
    next += n;
    if (n == 0) --working;
  }
#else
  (void)todo, (void)chunk, (void)on_lines;
#endif
}

void mpi_work(const std::function<std::string(const std::vector<int>&)>& run_chunk) {
#ifdef SMCV_HAVE_MPI
  std::string lines;
  while (true) {
    MPI_Send(lines.data(), static_cast<int>(lines.size()), MPI_CHAR, 0, kTagLines, MPI_COMM_WORLD);
    MPI_Status status;
    MPI_Probe(0, kTagChunk, MPI_COMM_WORLD, &status);
    int n = 0;
    MPI_Get_count(&status, MPI_INT, &n);
    std::vector<int> indices(static_cast<std::size_t>(n));
    MPI_Recv(indices.data(), n, MPI_INT, 0, kTagChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (n == 0) return;
    lines = run_chunk(indices);
  }
#else
  (void)run_chunk;
#endif
}

void mpi_broadcast(std::string& text) {
#ifdef SMCV_HAVE_MPI
  if (!g_active || mpi_size() < 2) return;
  unsigned long long bytes = text.size();
  MPI_Bcast(&bytes, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(bytes));
  MPI_Bcast(text.data(), static_cast<int>(bytes), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
  (void)text;
#endif
}

}  // namespace smcv::analysis
