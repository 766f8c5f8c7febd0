#pragma once
// A dense, strictly convex QP with box constraints,
//   min 1/2 x^T G x + d^T x   s.t.  lo <= x <= hi,   G symmetric positive definite,
// by the primal active-set method (Nocedal and Wright, Numerical Optimization, 2nd ed., Algorithm 16.3,
// with bounds as the constraints): the working set W holds the variables fixed at a bound; each
// iteration minimizes over the free ones (one Cholesky factorization of G_FF, in place), steps toward
// that minimizer as far as the box allows and fixes the blocking variable, or, at the minimizer,
// releases the bound whose multiplier (g_i at a lower bound, -g_i at an upper one, g = G x + d) is the
// most negative. The start x (clamped into the box) and the bounds it touches with an outward gradient
// are the first iterate and W: warm-started from the previous solution of a slowly changing problem
// it ends after one or two factorizations.
//
// Why here and not a packaged solver: Debian 12 packages ALGLIB's minqp (four algorithms, measured in
// docs/benchmarks.md: the fastest here, BLEIC, makes the predictive step 24 us where this one makes it 9 us)
// and dlib's solve_qp_box_constrained (iterating to a tolerance: 21-31 iterations from a cold start on an
// interior optimum, 17-23 us, where this one takes one factorization, 6 us); Clp (sparse, LP-first) was not
// measured. tests/test_box_qp.cpp checks it against Ipopt, tests/test_model_free.cpp against ALGLIB.
//
// solve() allocates nothing (the workspace is sized by the constructor) and throws nothing.
#include <Eigen/Core>

namespace smcv::numerics {

struct BoxQpStatus {
  bool ok = false;       // converged: every multiplier >= -tolerance and the free gradient zero
  int iterations = 0;    // factorizations
  int active = 0;        // variables at a bound at the solution
};

class BoxQp {
 public:
  explicit BoxQp(int n);   // n >= 1 variables
  int size() const { return static_cast<int>(free_.size()); }
  // Solves the QP from the start x (overwritten with the solution). G n x n (only its lower triangle is
  // read), d, lo, hi of size n, lo <= hi. Not ok: G_FF not positive definite, a non-finite iterate, or more
  // than max_iterations() factorizations (x is then the last feasible iterate).
  BoxQpStatus solve(const Eigen::MatrixXd& G, const Eigen::VectorXd& d, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi, Eigen::VectorXd& x);
  int max_iterations() const { return 4 * size() + 10; }

 private:
  enum : signed char { kFree = 0, kLower = 1, kUpper = 2 };
  Eigen::Matrix<signed char, Eigen::Dynamic, 1> state_;
  Eigen::VectorXi free_;    // indices of the free variables, the first k entries
  Eigen::MatrixXd H_;       // G_FF gathered, factorized in place
  Eigen::VectorXd rhs_, g_;
};

}  // namespace smcv::numerics
