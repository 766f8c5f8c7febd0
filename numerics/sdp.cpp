#include "numerics/sdp.hpp"

#include <cstdio>
#include <cstdlib>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/errors.hpp"

extern "C" {
#include <csdp/declarations.h>
}

namespace smcv::numerics {

namespace {

const char* meaning_of(int code) {
  switch (code) {
    case 0: return "solved";
    case 1: return "primal infeasible (the objective is unbounded below on the LMI)";
    case 2: return "dual infeasible (the LMI has no solution)";
    case 3: return "partial success (full accuracy not reached)";
    case 4: return "maximum iterations reached";
    case 5: return "stuck at the edge of primal feasibility";
    case 6: return "stuck at the edge of dual feasibility";
    case 7: return "lack of progress";
    case 8: return "X, Z or O singular";
    case 9: return "NaN or Inf detected";
    default: return "unknown return code";
  }
}

int csdp_index(int i, int j, int lda) { return (j - 1) * lda + i - 1; }   // CSDP's ijtok, 1-based

template <class T>
T* alloc(std::size_t count) {
  auto* p = static_cast<T*>(std::calloc(count, sizeof(T)));
  if (!p) throw std::bad_alloc();
  return p;
}

// stdout closed for the solver's iteration log, restored on destruction.
class QuietStdout {
 public:
  QuietStdout() {
    std::fflush(stdout);
    saved_ = dup(1);
    const int null = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) dup2(null, 1);
    if (null >= 0) close(null);
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      dup2(saved_, 1);
      close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

SdpResult solve_lmi(const std::vector<LmiBlock>& blocks, const Eigen::VectorXd& c) {
  const int k = static_cast<int>(c.size());
  if (k == 0 || blocks.empty() || !c.allFinite()) throw core::InvalidParameter("solve_lmi: no variables, no blocks or a non-finite objective");
  int n = 0;
  for (const auto& b : blocks) {
    if (b.F0.rows() != b.F0.cols() || b.F0.rows() == 0 || static_cast<int>(b.F.size()) != k || !b.F0.allFinite())
      throw core::InvalidParameter("solve_lmi: a block's F0 is not square, empty, non-finite, or the block has the wrong number of F_i");
    for (const auto& F : b.F)
      if (F.rows() != b.F0.rows() || F.cols() != b.F0.cols() || !F.allFinite())
        throw core::InvalidParameter("solve_lmi: an F_i does not match its block's size or is not finite");
    n += static_cast<int>(b.F0.rows());
  }
  const int nb = static_cast<int>(blocks.size());
  blockmatrix C{};
  C.nblocks = nb;
  C.blocks = alloc<blockrec>(static_cast<std::size_t>(nb + 1));
  for (int b = 1; b <= nb; ++b) {
    const auto& B = blocks[static_cast<std::size_t>(b - 1)];
    const int s = static_cast<int>(B.F0.rows());
    C.blocks[b].blocksize = s;
    if (B.diagonal) {
      C.blocks[b].blockcategory = DIAG;
      C.blocks[b].data.vec = alloc<double>(static_cast<std::size_t>(s + 1));
      for (int i = 1; i <= s; ++i) C.blocks[b].data.vec[i] = -B.F0(i - 1, i - 1);
    } else {
      C.blocks[b].blockcategory = MATRIX;
      C.blocks[b].data.mat = alloc<double>(static_cast<std::size_t>(s * s));
      for (int i = 1; i <= s; ++i)
        for (int j = 1; j <= s; ++j) C.blocks[b].data.mat[csdp_index(i, j, s)] = -B.F0(i - 1, j - 1);
    }
  }
  double* a = alloc<double>(static_cast<std::size_t>(k + 1));
  for (int i = 1; i <= k; ++i) a[i] = c(i - 1);
  auto* constraints = alloc<constraintmatrix>(static_cast<std::size_t>(k + 1));
  for (int i = 1; i <= k; ++i) {
    constraints[i].blocks = nullptr;
    for (int b = nb; b >= 1; --b) {   // prepended, so the list runs in increasing block order
      const auto& B = blocks[static_cast<std::size_t>(b - 1)];
      const auto& F = B.F[static_cast<std::size_t>(i - 1)];
      const int s = static_cast<int>(F.rows());
      int count = 0;
      for (int r = 0; r < s; ++r)
        for (int q = B.diagonal ? r : r; q < (B.diagonal ? r + 1 : s); ++q) count += F(r, q) != 0;
      if (count == 0) continue;
      auto* sb = alloc<sparseblock>(1);
      sb->blocknum = b;
      sb->blocksize = s;
      sb->constraintnum = i;
      sb->numentries = count;
      sb->entries = alloc<double>(static_cast<std::size_t>(count + 1));
      sb->iindices = alloc<int>(static_cast<std::size_t>(count + 1));
      sb->jindices = alloc<int>(static_cast<std::size_t>(count + 1));
      int e = 1;
      for (int r = 0; r < s; ++r)
        for (int q = r; q < (B.diagonal ? r + 1 : s); ++q)
          if (F(r, q) != 0) {
            sb->entries[e] = F(r, q);
            sb->iindices[e] = r + 1;
            sb->jindices[e] = q + 1;
            ++e;
          }
      sb->next = constraints[i].blocks;
      sb->nextbyblock = nullptr;
      constraints[i].blocks = sb;
    }
  }
  blockmatrix X{}, Z{};
  double* y = nullptr;
  double pobj = 0, dobj = 0;
  int code = 0;
  {
    const QuietStdout quiet;
    initsoln(n, k, C, a, constraints, &X, &y, &Z);   // CSDP's default start
    code = easy_sdp(n, k, C, a, constraints, 0.0, &X, &y, &Z, &pobj, &dobj);
  }
  SdpResult r;
  r.code = code;
  r.meaning = meaning_of(code);
  r.primal_objective = pobj;
  r.dual_objective = dobj;
  r.y = Eigen::VectorXd(k);
  for (int i = 1; i <= k; ++i) r.y(i - 1) = y[i];
  free_prob(n, k, C, a, constraints, X, y, Z);
  return r;
}

}  // namespace smcv::numerics
