#pragma once
// Utkin's observer, Section 2.2.1 (Shtessel et al. 2014, Chap. 3.2), for x' = A x + B u, y = C x
// (2.159)-(2.160) with xi = 0:
//   x^' = A x^ + B u + G nu,  nu_i = rho sgn(y~_i),  y~ = y^ - y                          (2.161)-(2.162)
// Design (the coordinate change the thesis refers to): x_c = T x with C T^-1 = [0 I_p]
// (output_coordinates.hpp), T A T^-1 = [A11 A12; A21 A22], G = T^-1 [L; -I_p] with L placing the
// eigenvalues of A_s = A11 + L A21 (SLICOT SB01BD on the dual pair; (A11, A21) is observable exactly
// when (A, C) is). In error coordinates e = T (x^ - x) = (e1, y~):
//   e1' = A11 e1 + A12 y~ + L nu,  y~' = A21 e1 + A22 y~ - nu,
// so y~ = 0 is kept while |(A21 e1)_i| < rho, and then e1' = A_s e1 (asymptotic convergence of x~).
// Gain: the thesis asks for rho "properly designed" for a "sufficiently bounded" x~(t0). With y^(t0) =
// y(t0) (y~(t0) = 0) and P_s from A_s^T P_s + P_s A_s = -I (SB03MD), ||e1||_Ps never grows on the
// sliding mode, so |(A21 e1)_i| <= sqrt(a_i^T P_s^-1 a_i) sqrt(lambda_max(P_s)) ||e1(t0)|| (a_i: the rows
// of A21) and rho above that (required_rho) keeps y~ = 0 from t0.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::estimators {

struct UtkinParams {
  Eigen::MatrixXd A, B, C;       // (2.159)-(2.160), 0 < p < n
  Eigen::VectorXcd poles;        // n - p eigenvalues of A11 + L A21, real part < 0, conjugate pairs
  double rho = 0;                // (2.162), > 0
};

// Shapes, (A, C) observable, the poles (n - p of them, in the open left half plane), rho > 0.
std::vector<core::Hypothesis> check(const UtkinParams& p);

class UtkinObserver {
 public:
  explicit UtkinObserver(const UtkinParams& p);   // throws core::InvalidParameter
  void reset(const Eigen::VectorXd& x_hat0) { xh_ = x_hat0; }
  // One explicit Euler step of (2.161) over dt for the held input u and the sampled output y.
  // No allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt);
  const Eigen::VectorXd& x_hat() const { return xh_; }
  const Eigen::MatrixXd& T() const { return T_; }
  const Eigen::MatrixXd& T_inv() const { return T_inv_; }
  const Eigen::MatrixXd& G() const { return G_; }
  const Eigen::MatrixXd& L() const { return L_; }
  const Eigen::MatrixXd& A_s() const { return A_s_; }       // A11 + L A21
  const Eigen::MatrixXd& A21() const { return A21_; }
  const Eigen::MatrixXd& A22() const { return A22_; }
  const Eigen::MatrixXd& P_s() const { return P_s_; }       // A_s^T P_s + P_s A_s = -I
  double rho() const { return p_.rho; }
  // The smallest rho that keeps y~ = 0 from t0 for ||e1(t0)|| <= e1_0 (the bound above).
  double required_rho(double e1_0) const;

 private:
  UtkinParams p_;
  Eigen::MatrixXd T_, T_inv_, G_, L_, A_s_, A21_, A22_, P_s_;
  Eigen::VectorXd xh_, nu_, dx_;
};

}  // namespace smcv::estimators
