#pragma once
// Set-point tracking with integral action, Section 2.1.1 (Edwards and Spurgeon 1998, Chap. 4), for
// x' = A x + B u + B xi (2.1), y_r = C_r x (2.40), ||xi|| <= xi_M, a reference w (2.44) converging to w_c:
//   regular form z = T x (2.41)-(2.43); the integral state mu' = w - y_r (2.46); the augmented state
//   zeta = (mu, z) with A* = [0 -C_r~; 0 A~], B* = [0; B~], N = [I; 0] (2.47)-(2.51);
//   sigma = S zeta, S = [S1 S2], S2 = I, S1 = M from pole placement of (A*11, A*12) (2.53)-(2.55);
//   u = -(S2 B~2)^-1 (S A* zeta - Upsilon sigma + S1 N1 w + k_s phi(P2, sigma)) (2.56),
//   k_s >= ||S2 B~2|| xi_M + gamma (2.57) ((2.57) prints zeta_M: the bound of the matched xi is meant),
//   so sigma' = Upsilon sigma - k_s phi + S2 B~2 xi (2.59), the form of (2.30): reaching within (2.39).
// On sigma = 0, zeta1' = (A*11 - A*12 M) zeta1 + N1 w (2.55), whatever xi is (the invariance of (2.10)).
// (A*11, A*12) is controllable when (A, B) is and (A, B, C_r) has no invariant zero at the origin
// (Edwards and Spurgeon 1998, Lemma 4.1): check() tests the zeros with SLICOT AB08ND.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::controllers {

struct IntegralTrackingParams {
  Eigen::MatrixXd A, B, Cr;     // (2.1), (2.40): n x n, n x m, m x n
  Eigen::VectorXcd poles;       // n poles of (2.55), open left half plane, conjugate pairs consecutive
  Eigen::MatrixXd Upsilon;      // m x m, Hurwitz (2.56)
  double xi_M = 0;              // (2.57), >= 0
  double gamma = 0;             // (2.57), > 0
};

// Shapes, (A, B, C_r) without an invariant zero at the origin, Hurwitz poles and Upsilon, xi_M >= 0, gamma > 0.
std::vector<core::Hypothesis> check(const IntegralTrackingParams& p);

class IntegralTrackingSmc {
 public:
  explicit IntegralTrackingSmc(const IntegralTrackingParams& p);   // throws core::InvalidParameter
  // u of (2.56) for the state x and the reference w, then mu advanced by dt (2.46); no allocation.
  const Eigen::VectorXd& step(const Eigen::VectorXd& x, const Eigen::VectorXd& w, double dt);
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const Eigen::VectorXd& zeta() const { return zeta_; }   // (mu, T x) (2.48)
  const Eigen::MatrixXd& P2() const { return P2_; }
  double ks() const { return ks_; }
  double lyapunov(const Eigen::VectorXd& sigma) const { return sigma.dot(P2_ * sigma); }
  // (2.39) for (2.59): sqrt(V(t0)) / (gamma sqrt(lambda_min(P2))) from x0 with mu(t0) = 0.
  double reaching_time_bound(const Eigen::VectorXd& x0) const;
  // The sliding dynamics (2.55): A*11 - A*12 M (n x n), A*12 (n x m), and N1 (n x m).
  const Eigen::MatrixXd& sliding_matrix() const { return As_; }
  const Eigen::MatrixXd& A12_star() const { return A12s_; }
  const Eigen::MatrixXd& N1() const { return N1_; }

 private:
  IntegralTrackingParams p_;
  Eigen::MatrixXd T_, P2_, As_, A12s_, N1_, S_;
  // [S; P2 S; -B2^-1 (S A* - Upsilon S); B2^-1 P2 S]: sigma, P2 sigma and the terms of (2.56) from one
  // product with zeta; -B2^-1 S1 N1 for the reference; [T; C_r] for z and y_r from one product with x.
  Eigen::MatrixXd stacked_, reference_, TC_;
  Eigen::VectorXd zeta_, sigma_, Psigma_, u_, parts_, tc_;
  double ks_ = 0, lambda_min_ = 0;
};

}  // namespace smcv::controllers
