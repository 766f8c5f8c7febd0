#pragma once
// The nonlinear MIMO relay controller of Section 2.1.2 (Slotine and Li 1991, Chap. 7.4) for sliding
// variables with sigma' = a + B u, the true a and B known only through a~ and B~:
//   |a_i - a~_i| <= a_M,i (2.85),  B = (I + Delta) B~ (2.86),  |Delta_ij| < D_ij, D_ii < 1 (2.87),
//   lambda_max(D) < 1 (2.88);
//   u = -B~^-1 (a~ + rho + theta(k, sigma)),  theta_i = k_i sgn(sigma_i)                    (2.89)-(2.91)
//   (I - D) k = z,  z_i = a_M,i + sum_j D_ij |a~_j + rho_j| + mu_i / sqrt2                  (2.96)-(2.97)
// D is non-negative; with spectral radius below one, (I - D)^-1 = sum D^k is non-negative (Frobenius-
// Perron, Slotine and Li 1991), so k >= 0: check() tests both. The reachability condition (2.82) then
// holds and each sigma_i reaches zero within sqrt2 |sigma_i(t0)| / mu_i (2.84).
// Implicit option (discretization.hpp): on the nominal sigma' = -rho - theta the one-step inclusion gives
// theta_i = clamp((sigma_i - dt rho_i) / dt, -k_i, k_i) in place of k_i sgn(sigma_i).
#include <vector>

#include <Eigen/Core>

#include "numerics/discretization.hpp"
#include "core/records.hpp"

namespace smcv::controllers {

struct MimoRelayParams {
  Eigen::MatrixXd B_nom;        // B~, m x m, invertible (2.86)
  Eigen::MatrixXd D;            // m x m, D_ij >= 0, D_ii < 1, spectral radius < 1 (2.87)-(2.88)
  Eigen::VectorXd a_M;          // (2.85), >= 0
  Eigen::VectorXd mu;           // (2.82), > 0
  numerics::Discretization discretization = numerics::Discretization::explicit_euler;
  double dt = 0;                // the sample time, > 0 for the implicit form
};

std::vector<core::Hypothesis> check(const MimoRelayParams& p);

class MimoRelaySmc {
 public:
  explicit MimoRelaySmc(const MimoRelayParams& p);   // throws core::InvalidParameter
  // u of (2.89) for sigma, the nominal a~ and rho (2.79); no allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& sigma, const Eigen::VectorXd& a_nom, const Eigen::VectorXd& rho);
  const Eigen::VectorXd& gains() const { return k_; }   // k of the last step (2.96)

 private:
  MimoRelayParams p_;
  Eigen::MatrixXd B_inv_, IminusD_inv_;
  Eigen::VectorXd z_, k_, v_, u_;
};

// (2.84): the time within which sigma_i reaches zero from sigma_i(t0).
double relay_reaching_time_bound(double sigma0, double mu);

}  // namespace smcv::controllers
