#pragma once
// Output-feedback sliding mode control (Section 2.1.1, (2.60)-(2.62); Edwards and Spurgeon 1998, Chap. 5.3-5.4)
// for x' = A x + B u + B xi (2.1) with only y = C x measured (2.60), p outputs, m <= p < n inputs:
//   rank(C B) = m and the dimensional requirement m + p + 1 >= n (2.61);
//   sigma = S x = F y with S = F C (2.62).
// The surface in regular form (2.3)-(2.7), S = [M I] T (S2 = I), lies in the row space of C iff [M I] T N = 0
// for a basis N of ker C: with T N = [N1; N2], M N1 = -N2, so M = M0 + K Pi^T with M0 = -N2 N1^+ and Pi an
// orthonormal basis of range(N1)'s complement ((n - m) x (p - m)). The sliding motion z1' = (A11 - A12 M) z1 (2.10)
// is then A11 - A12 M0 - A12 K Pi^T: the reduced static output feedback problem of Edwards and Spurgeon's
// Chap. 5.3, here found by minimizing its spectral abscissa over K (ALGLIB's nonsmooth solver, minns); with
// p = m there is no K and the sliding motion is fixed (the invariant zeros).
// The law uses sigma only: u = -(S B)^-1 (-Upsilon sigma + rho P2 sigma / ||P2 sigma||), Upsilon^T P2 + P2 Upsilon = -I,
// so sigma' = S A x + Upsilon sigma - rho P2 sigma / ||P2 sigma|| + S B xi; while ||x|| <= x_M,
// rho = ||S A|| x_M + ||S B|| xi_M + gamma keeps (2.39)'s reaching time sqrt(V(t0)) / (gamma sqrt(lambda_min(P2))).
#include <vector>

#include <Eigen/Core>

#include "controllers/linear_smc/linear_smc.hpp"
#include "core/records.hpp"

namespace smcv::controllers {

// rank(C B) = m, m <= p < n, and (2.61).
std::vector<core::Hypothesis> output_feedback_conditions(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                         const Eigen::MatrixXd& C);

struct OutputSurface {
  Eigen::MatrixXd S, F;         // sigma = S x = F y, S = F C (2.62)
  Eigen::MatrixXd M, A_s;       // z2 = -M z1 on the surface, the sliding motion A11 - A12 M (2.10)
  double spectral_abscissa = 0; // max Re eig(A_s)
};

// The sliding motion of S = [M I] T restricted to S = F C: M = M0 + K Pi^T.
OutputSurface output_surface(const RegularForm& rf, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K);

// K minimizing the sliding motion's spectral abscissa (from K = 0); throws core::InvalidParameter naming the rule
// when (2.61) or rank(C B) = m fails, or when no K brings the abscissa to -margin or below.
OutputSurface design_output_surface(const RegularForm& rf, const Eigen::MatrixXd& C, double margin);

struct OutputFeedbackParams {
  Eigen::MatrixXd A, B, C, F;   // the plant (2.1), (2.60) and sigma = F y (2.62)
  Eigen::MatrixXd Upsilon;      // m x m, Hurwitz
  double x_M = 0;               // the state bound the gain is sized for, > 0 (an assumption a run monitors)
  double xi_M = 0;              // ||xi|| <= xi_M, >= 0
  double gamma = 0;             // the reaching margin, > 0
};

std::vector<core::Hypothesis> check(const OutputFeedbackParams& p);

class OutputFeedbackSmc {
 public:
  explicit OutputFeedbackSmc(const OutputFeedbackParams& p);   // throws core::InvalidParameter
  // u(y); no allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& y);
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const Eigen::MatrixXd& P2() const { return P2_; }
  double rho() const { return rho_; }
  double lyapunov(const Eigen::VectorXd& sigma) const;   // sigma^T P2 sigma
  // (2.39) from sigma(t0) = F C x0, valid while ||x|| <= x_M.
  double reaching_time_bound(const Eigen::VectorXd& x0) const;

 private:
  OutputFeedbackParams p_;
  Eigen::MatrixXd SB_inv_, P2_;
  Eigen::VectorXd sigma_, Psigma_, u_;
  double rho_ = 0, lambda_min_ = 0;
};

}  // namespace smcv::controllers
