#pragma once
// The soft-constrained QP of Appendix B, (B.4)-(B.7), with its slacks eliminated:
//   min_x 1/2 x^T G x + d^T x + w/2 sum_i max(0, a_i x - b_i)^2   s.t.  lo <= x <= hi,
// the same optimum as min 1/2 x^T G x + d^T x + w/2 ||nu||^2 over A x - nu <= b, nu >= 0 and the box, with
// nu = max(0, A x - b) (for fixed x the slacks' problem separates row by row). The objective f is convex
// and once differentiable; its Hessian is G + w A_V^T A_V on the region where exactly the rows V are
// violated. Newton's method on that structure: with V the rows violated at x, the box QP of the model
// f_V = 1/2 x^T (G + w A_V^T A_V) x + (d - w A_V^T b_V)^T x (BoxQp, warm-started from x) gives x^; if the
// rows violated at x^ are V again, x^ is optimal (f and f_V agree there with their gradients, and f is
// convex); else x moves to the minimizer of f on the segment [x, x^] (an exact line search: f' is
// piecewise linear along it), which decreases f because x^ - x is a descent direction of f_V at x and
// f_V and f have the same gradient at x. G symmetric positive definite, w > 0.
//
// solve() allocates nothing (the workspace is sized by the constructor) and throws nothing.
#include <Eigen/Core>

#include "numerics/box_qp.hpp"

namespace smcv::numerics {

struct SoftRowQpStatus {
  bool ok = false;
  int newton_steps = 0;    // box QPs solved
  int factorizations = 0;  // in all of them
  int violated = 0;        // rows with a_i x > b_i at the solution
};

class SoftRowQp {
 public:
  SoftRowQp(int n, int rows);   // n >= 1 variables, rows >= 1
  // Solves from the start x (overwritten with the solution); A rows x n, b of size rows. Not ok: a box QP
  // failed, a non-finite iterate, or more than max_newton_steps() steps (x is then the last iterate).
  SoftRowQpStatus solve(const Eigen::MatrixXd& G, const Eigen::VectorXd& d, const Eigen::MatrixXd& A,
                        const Eigen::VectorXd& b, double w, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                        Eigen::VectorXd& x);
  static constexpr int max_newton_steps() { return 50; }

 private:
  // Rows violated at `x` into violated_ (sorted); returns their number.
  int violated_rows(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x);
  BoxQp box_;
  Eigen::MatrixXd H_, AV_;
  Eigen::VectorXd q_, xhat_, p_, r_, Ap_;
  Eigen::VectorXi violated_, previous_;
};

}  // namespace smcv::numerics
