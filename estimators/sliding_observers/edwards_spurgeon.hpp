#pragma once
// The Edwards-Spurgeon observer, Section 2.2.1 (Edwards and Spurgeon 1994, 1998 Chap. 6.3; Edwards,
// Spurgeon and Patton 2000), for x' = A x + B u + M xi, ||xi|| <= xi_M, y = C x, q <= p < n:
//   x^' = A x^ + B u - G_l y~ + G_n nu,  nu = -rho ||M|| P2 e_y / ||P2 e_y||  (0 at P2 e_y = 0)  (2.171)-(2.172)
// Existence (Edwards et al. 2000, Proposition 1), checked before anything is built:
//   rank(C M) = q (2.173) and every invariant zero of (A, M, C) in the open left half plane
//   (2.174)-(2.175), computed by SLICOT AB08ND.
// Canonical form (2.176) (Edwards and Spurgeon 1998, Chap. 6.3.1), built as T = T_L T_r T_b T_c:
//   T_c = [N^T; C] makes the outputs the last p states; T_b = [I, -M1 M2^+; 0, I] zeroes M's top block;
//   T_r = diag(I, R) rotates the outputs (R M2 = [0; M0], QR) so only q of them see xi; T_L = [I, L; 0, I]
//   with L = [L0 0] (L M2 = 0 keeps M's top block zero) and A11 + L0 A211 stable (the detectable pair,
//   whose undetectable modes are the invariant zeros; SB02OD on the dual pair). Then
//   T M = [0; M2c], C T^-1 = [0 R^T], A_bar = T A T^-1 with A_bar11 stable and, from (2.177),
//   e1' = A_bar11 e1,   e_y' = A_bar21 e1 + A_s22 e_y + nu - M2c xi   (e = T x~, e_y = R y~).
// G_l = T^-1 [A_bar12; A_bar22 - A_s22] R, the R because (2.177) is written for C T^-1 = [0 I].
// A_s22 = diag(poles) (any stable matrix in the thesis; diagonal, so (2.178)'s A P2 + P2 A^T = -Q and
// the A^T P2 + P2 A = -Q the Lyapunov argument needs coincide), P2 from (2.178) with Q = I (SB03MD).
// Gain: (2.179) asks rho >= xi_M + eta. With V2 = e_y^T P2 e_y, V2' <= 2 ||P2 e_y|| (||A_bar21|| ||e1||
// + ||M2c|| xi_M - rho ||M||), so sliding is reached within sqrt(V2(t0)) / (eta ||M|| sqrt(lambda_min(P2)))
// when rho ||M|| >= ||A_bar21|| sup ||e1|| + ||M2c|| xi_M + eta ||M|| (required_rho); (2.179) is that
// condition at e1 = 0 and ||C M|| <= ||M||. The study reports both.
// Reconstruction (2.180): xi^ = (M2c^T M2c)^-1 M2c^T nu_delta, nu_delta = -rho ||M|| P2 e_y / (||P2 e_y|| +
// delta): the thesis's M and P2 y~ read in the canonical coordinates (M2c, e_y). With delta > 0 the
// observer applies nu_delta itself (the sampled relay's value is not its equivalent value), so xi^ is
// the injection it acts with; ||P2 e_y|| then settles below s_max = delta r / (1 - r), r = ||M2c|| xi_M /
// (rho ||M||), and at a steady fault ||xi^ - xi|| <= ||M2c^+|| (||A_s22|| s_max / lambda_min(P2) +
// ||A_bar21|| ||e1||) (reconstruction_bound).
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::estimators {

struct EdwardsSpurgeonParams {
  Eigen::MatrixXd A, B, M, C;     // (2.159)-(2.160), q <= p < n (2.169)
  Eigen::VectorXd poles;          // the p eigenvalues of A_s22 = diag(poles), < 0
  Eigen::VectorXd e1_poles;       // unused when empty: A_bar11 then comes from the Riccati design (weights I)
  double rho = 0;                 // (2.172), > 0
  double delta = 0;               // (2.180), >= 0; 0: the discontinuous (2.172)
};

// Shapes, (2.169), M of full column rank, (2.173) rank(CM) = q, (2.174)-(2.175) every invariant zero
// stable (naming the zeros), poles < 0, rho > 0, delta >= 0.
std::vector<core::Hypothesis> check(const EdwardsSpurgeonParams& p);

class EdwardsSpurgeonObserver {
 public:
  explicit EdwardsSpurgeonObserver(const EdwardsSpurgeonParams& p);   // throws core::InvalidParameter
  void reset(const Eigen::VectorXd& x_hat0) { xh_ = x_hat0; }
  // One explicit Euler step of (2.171) over dt. No allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt);
  const Eigen::VectorXd& x_hat() const { return xh_; }
  const Eigen::VectorXd& xi_hat() const { return xi_hat_; }   // (2.180) at the last step
  const Eigen::VectorXd& e_y() const { return ey_; }
  const Eigen::MatrixXd& T() const { return T_; }
  const Eigen::MatrixXd& A_bar() const { return A_bar_; }
  const Eigen::MatrixXd& M2c() const { return M2c_; }
  const Eigen::MatrixXd& P2() const { return P2_; }
  const Eigen::MatrixXd& P1() const { return P1_; }   // A_bar11^T P1 + P1 A_bar11 = -I
  const Eigen::MatrixXd& G_l() const { return Gl_; }
  const Eigen::MatrixXd& G_n() const { return Gn_; }
  double M_norm() const { return M_norm_; }
  // rho ||M|| >= ||A_bar21|| e1_sup + ||M2c|| xi_M + eta ||M||, solved for rho.
  double required_rho(double e1_sup, double xi_M, double eta) const;
  // sqrt(V2(t0)) / (eta ||M|| sqrt(lambda_min(P2))).
  double reaching_time_bound(const Eigen::VectorXd& e_y0, double eta) const;
  // The steady-fault bound on ||xi^ - xi|| above, for ||e1|| = e1_norm.
  double reconstruction_bound(double xi_M, double e1_norm) const;

 private:
  EdwardsSpurgeonParams p_;
  Eigen::MatrixXd T_, A_bar_, M2c_, P2_, P1_, Gl_, Gn_, R_, fault_map_;
  double M_norm_ = 0;
  Eigen::VectorXd xh_, ytil_, ey_, nu_, xi_hat_, dx_;
};

}  // namespace smcv::estimators
