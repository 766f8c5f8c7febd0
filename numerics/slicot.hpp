#pragma once
// The control-design numerics of Chapter 2 from SLICOT (Debian libslicot-dev), behind one thin
// wrapper: continuous-time Lyapunov (SB03MD), algebraic Riccati (SB02OD), pole placement (SB01BD)
// and invariant zeros (AB08ND, then the generalized eigenvalues of its pencil). Every function checks
// its arguments first (dimensions, finiteness: core::InvalidParameter naming the argument) and
// returns the routine's INFO in a SlicotStatus instead of throwing on a numerical failure: a
// singular pencil, an uncontrollable pair, a failed QR iteration are results the caller reports.
// Matrices are column-major, as Fortran expects (Eigen's default).
#include <string>

#include <Eigen/Core>

namespace smcv::numerics {

struct SlicotStatus {
  bool ok = false;
  int info = 0;                 // the routine's INFO (0: success)
  std::string routine;          // "SB03MD", ...
  std::string what;             // empty when ok
};

// A X + X A^T + Q = 0 for symmetric Q (SB03MD with op(A) = A^T, its scale folded in).
struct LyapunovSolution {
  Eigen::MatrixXd X;
  double separation = 0;        // sep(A^T, -A): how far A and -A^T are from sharing an eigenvalue
  SlicotStatus status;
};
LyapunovSolution solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

// Q + A^T X + X A - X B R^-1 B^T X = 0, the stabilizing solution (SB02OD, stable eigenvalues first);
// R symmetric positive definite, Q symmetric. K = R^-1 B^T X is the LQR gain, u = -K x.
struct RiccatiSolution {
  Eigen::MatrixXd X, K;
  Eigen::VectorXcd closed_loop_poles;   // of A - B K, from the pencil
  double rcond = 0;                     // reciprocal condition of the system giving X
  SlicotStatus status;
};
RiccatiSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

// F with eig(A + B F) = poles (every eigenvalue of A moved; complex poles as conjugate pairs, SB01BD).
// An uncontrollable pair leaves some eigenvalues unassigned: status.ok is false and says how many.
struct PolePlacement {
  Eigen::MatrixXd F;
  int assigned = 0, uncontrollable = 0;
  int warnings = 0;                     // SB01BD's IWARN: ||F|| > 100 ||A|| / ||B|| steps
  SlicotStatus status;
};
PolePlacement place_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles);

// The finite invariant zeros of (A, B, C, D) and the normal rank of its transfer matrix (AB08ND).
struct InvariantZeros {
  Eigen::VectorXcd zeros;
  int normal_rank = 0;
  SlicotStatus status;
};
InvariantZeros invariant_zeros(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                               const Eigen::MatrixXd& D);

}  // namespace smcv::numerics
