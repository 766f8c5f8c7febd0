#include "numerics/slicot.hpp"

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "core/errors.hpp"

// SLICOT 5.0's Fortran entry points (gfortran: lower case, trailing underscore, CHARACTER*1 lengths
// passed by value after the other arguments).
extern "C" {
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n, double* a,
             const int* lda, double* u, const int* ldu, double* c, const int* ldc, double* scale, double* sep,
             double* ferr, double* wr, double* wi, int* iwork, double* dwork, const int* ldwork, int* info,
             std::size_t, std::size_t, std::size_t, std::size_t);
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl,
             const char* sort, const int* n, const int* m, const int* p, const double* a, const int* lda,
             const double* b, const int* ldb, const double* q, const int* ldq, const double* r, const int* ldr,
             const double* l, const int* ldl, double* rcond, double* x, const int* ldx, double* alfar, double* alfai,
             double* beta, double* s, const int* lds, double* t, const int* ldt, double* u, const int* ldu,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork, int* info, std::size_t,
             std::size_t, std::size_t, std::size_t, std::size_t, std::size_t);
void sb01bd_(const char* dico, const int* n, const int* m, const int* np, const double* alpha, double* a,
             const int* lda, const double* b, const int* ldb, double* wr, double* wi, int* nfp, int* nap, int* nup,
             double* f, const int* ldf, double* z, const int* ldz, const double* tol, double* dwork,
             const int* ldwork, int* iwarn, int* info, std::size_t);
void ab08nd_(const char* equil, const int* n, const int* m, const int* p, const double* a, const int* lda,
             const double* b, const int* ldb, const double* c, const int* ldc, const double* d, const int* ldd,
             int* nu, int* rank, int* dinfz, int* nkror, int* nkrol, int* infz, int* kronr, int* kronl, double* af,
             const int* ldaf, double* bf, const int* ldbf, const double* tol, int* iwork, double* dwork,
             const int* ldwork, int* info, std::size_t);
}

namespace smcv::numerics {

namespace {

void require_shape(const char* name, const Eigen::MatrixXd& M, long rows, long cols, const char* routine) {
  if (M.rows() != rows || M.cols() != cols)
    throw core::InvalidParameter(fmt::format("{}: {} is {}x{}, must be {}x{}", routine, name, M.rows(), M.cols(), rows, cols));
  if (!M.allFinite()) throw core::InvalidParameter(fmt::format("{}: {} has a non-finite entry", routine, name));
}

void require_symmetric(const char* name, const Eigen::MatrixXd& M, const char* routine) {
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + M.cwiseAbs().maxCoeff()))
    throw core::InvalidParameter(fmt::format("{}: {} must be symmetric", routine, name));
}

SlicotStatus status_of(const char* routine, int info, std::string what) {
  return {info == 0, info, routine, info == 0 ? std::string() : std::move(what)};
}

int ld(long n) { return static_cast<int>(std::max(1L, n)); }

}  // namespace

LyapunovSolution solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const int n = static_cast<int>(A.rows());
  require_shape("A", A, n, n, "SB03MD");
  require_shape("Q", Q, n, n, "SB03MD");
  require_symmetric("Q", Q, "SB03MD");
  LyapunovSolution r;
  Eigen::MatrixXd a = A, u(ld(n), ld(n)), c = -Q;
  Eigen::VectorXd wr(ld(n)), wi(ld(n));
  std::vector<int> iwork(static_cast<std::size_t>(std::max(1, n * n)));
  const int ldwork = std::max({1, 2 * n * n, 3 * n}) + 8 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double scale = 1, sep = 0, ferr = 0;
  int info = 0;
  const int lda = ld(n);
  // op(A) = A^T: op(A)^T X + X op(A) = A X + X A^T = scale C with C = -Q.
  sb03md_("C", "B", "N", "T", &n, a.data(), &lda, u.data(), &lda, c.data(), &lda, &scale, &sep, &ferr, wr.data(),
          wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  r.status = status_of("SB03MD", info, info == n + 1 ? "A and -A^T have (nearly) common eigenvalues: X is not unique"
                                                     : fmt::format("INFO = {}", info));
  r.X = n > 0 ? Eigen::MatrixXd(c / scale) : Eigen::MatrixXd(0, 0);
  r.separation = sep;
  return r;
}

RiccatiSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  require_shape("A", A, n, n, "SB02OD");
  require_shape("B", B, n, m, "SB02OD");
  require_shape("Q", Q, n, n, "SB02OD");
  require_shape("R", R, m, m, "SB02OD");
  require_symmetric("Q", Q, "SB02OD");
  require_symmetric("R", R, "SB02OD");
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) throw core::InvalidParameter("SB02OD: R must be positive definite (LQR (2.11))");
  RiccatiSolution r;
  const int p = 0, ldn = ld(n), ld2n = ld(2 * n), ld2nm = ld(2 * n + m), ldm = ld(m);
  Eigen::MatrixXd x(ldn, ldn), s(ld2nm, ld2nm), t(ld2nm, ld(2 * n)), u(ld2n, ld(2 * n)), l(1, 1);
  Eigen::VectorXd alfar(ld(2 * n)), alfai(ld(2 * n)), beta(ld(2 * n));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({1, m, 2 * n}))), bwork(static_cast<std::size_t>(ld(2 * n)));
  const int ldwork = std::max({7 * (2 * n + 1) + 16, 16 * n, 2 * n + m, 3 * m}) + 64 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double rcond = 0, tol = 0;
  int info = 0, one = 1;
  sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &p, A.data(), &ldn, B.data(), &ldn, Q.data(), &ldn, R.data(), &ldm,
          l.data(), &one, &rcond, x.data(), &ldn, alfar.data(), alfai.data(), beta.data(), s.data(), &ld2nm, t.data(),
          &ld2nm, u.data(), &ld2n, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  static const char* const reasons[] = {"", "the extended pencil is singular", "the QZ algorithm failed",
                                        "reordering the eigenvalues failed",
                                        "roundoff moved eigenvalues across the imaginary axis",
                                        "the stable subspace does not have dimension n ((A, B) not stabilizable?)",
                                        "a singular matrix occurred in computing X"};
  r.status = status_of("SB02OD", info, info > 0 && info <= 6 ? reasons[info] : fmt::format("INFO = {}", info));
  r.rcond = rcond;
  if (!r.status.ok) return r;
  r.X = x.topLeftCorner(n, n);
  r.X = 0.5 * (r.X + r.X.transpose()).eval();
  r.K = llt.solve(B.transpose() * r.X);
  r.closed_loop_poles.resize(n);
  for (int i = 0; i < n; ++i) r.closed_loop_poles(i) = std::complex<double>(alfar(i), alfai(i)) / beta(i);
  return r;
}

PolePlacement place_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  require_shape("A", A, n, n, "SB01BD");
  require_shape("B", B, n, m, "SB01BD");
  if (poles.size() != n) throw core::InvalidParameter(fmt::format("SB01BD: {} poles for n = {} states", poles.size(), n));
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(poles(i).real()) || !std::isfinite(poles(i).imag()))
      throw core::InvalidParameter(fmt::format("SB01BD: pole {} is not finite", i));
    if (poles(i).imag() != 0) {   // conjugate pairs, consecutive
      const bool first = i + 1 < n && poles(i + 1) == std::conj(poles(i));
      const bool second = i > 0 && poles(i - 1) == std::conj(poles(i));
      if (!first && !second)
        throw core::InvalidParameter(fmt::format("SB01BD: pole {} = {}{:+}i has no conjugate beside it", i,
                                                 poles(i).real(), poles(i).imag()));
    }
  }
  PolePlacement r;
  Eigen::MatrixXd a = A, f(ld(m), ld(n)), z(ld(n), ld(n));
  Eigen::VectorXd wr = poles.real(), wi = poles.imag();
  const int ldn = ld(n), ldm = ld(m), ldwork = std::max({1, 5 * m, 5 * n, 2 * n + 4 * m}) + 32 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const double alpha = -std::numeric_limits<double>::max(), tol = 0;   // no eigenvalue of A is kept
  int nfp = 0, nap = 0, nup = 0, iwarn = 0, info = 0;
  sb01bd_("C", &n, &m, &n, &alpha, a.data(), &ldn, B.data(), &ldn, wr.data(), wi.data(), &nfp, &nap, &nup, f.data(),
          &ldm, z.data(), &ldn, &tol, dwork.data(), &ldwork, &iwarn, &info, 1);
  r.F = f.topLeftCorner(m, n);
  r.assigned = nap;
  r.uncontrollable = nup;
  r.warnings = iwarn;
  r.status = status_of("SB01BD", info, fmt::format("INFO = {}", info));
  if (r.status.ok && nap < n)
    r.status = {false, info, "SB01BD",
                fmt::format("{} of {} poles assigned: (A, B) has {} uncontrollable eigenvalues", nap, n, nup)};
  return r;
}

InvariantZeros invariant_zeros(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                               const Eigen::MatrixXd& D) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = static_cast<int>(C.rows());
  require_shape("A", A, n, n, "AB08ND");
  require_shape("B", B, n, m, "AB08ND");
  require_shape("C", C, p, n, "AB08ND");
  require_shape("D", D, p, m, "AB08ND");
  InvariantZeros r;
  const int ldaf = ld(n + m), ldbf = ld(n + p), s = std::max(m, p);
  Eigen::MatrixXd af(ldaf, ld(n + std::min(p, m))), bf(ldbf, ld(n + m));
  std::vector<int> infz(static_cast<std::size_t>(ld(n))), kronr(static_cast<std::size_t>(std::max(n, m) + 1)),
      kronl(static_cast<std::size_t>(std::max(n, p) + 1)), iwork(static_cast<std::size_t>(std::max(1, s)));
  const int ldwork = std::max(s, n) + std::max(3 * s - 1, n + s) + 64 * (n + s + 1);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int nu = 0, rank = 0, dinfz = 0, nkror = 0, nkrol = 0, info = 0;
  const double tol = 0;
  const int lda = ld(n), ldc = ld(p);
  ab08nd_("N", &n, &m, &p, A.data(), &lda, B.data(), &lda, C.data(), &ldc, D.data(), &ldc, &nu, &rank, &dinfz, &nkror,
          &nkrol, infz.data(), kronr.data(), kronl.data(), af.data(), &ldaf, bf.data(), &ldbf, &tol, iwork.data(),
          dwork.data(), &ldwork, &info, 1);
  r.status = status_of("AB08ND", info, fmt::format("INFO = {}", info));
  r.normal_rank = rank;
  if (!r.status.ok || nu == 0) return r;
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(af.topLeftCorner(nu, nu), bf.topLeftCorner(nu, nu), false);
  if (ges.info() != Eigen::Success) {
    r.status = {false, 0, "AB08ND", "the generalized eigenvalues of the zero pencil did not converge"};
    return r;
  }
  r.zeros = ges.alphas().cwiseQuotient(ges.betas().cast<std::complex<double>>());
  return r;
}

}  // namespace smcv::numerics
