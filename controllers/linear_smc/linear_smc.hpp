#pragma once
// Linear sliding mode control of Section 2.1.1 (Edwards and Spurgeon 1998, Chap. 3-4) for
// x' = A x + B u + B xi (2.1), ||xi|| <= xi_M (2.26):
//   regular form z = T x by the QL decomposition of B, T = Q^T, T B = [0; B2] (2.3)-(2.7);
//   the sliding surface sigma = S x with S = S2 [M  I] T (S2 = I), z2 = -M z1 (2.8)-(2.9), chosen by
//   pole placement of (A11, A12) (2.10) or by the LQR problem (2.11)-(2.16);
//   u = u_l + u_nl, u_l = -(SB)^-1 (SA - Upsilon S) x (2.18), u_nl = -(SB)^-1 k_s phi(P2, sigma) (2.23)-(2.24),
//   with Upsilon^T P2 + P2 Upsilon = -I ((2.27) prints it transposed; the proof of (2.39) needs this form)
//   and k_s >= ||SB|| xi_M + gamma (2.25);
//   reaching time t_r <= sqrt(V(t0)) / (gamma sqrt(lambda_min(P2))), V = sigma^T P2 sigma (2.39).
// With a boundary layer delta > 0 (Section 2.1.4), phi = P2 sigma / delta while ||P2 sigma|| < delta
// (2.119) and the unit vector outside (2.120). (2.118) writes the layer as sigma^T P2 sigma < delta^2 / 2
// while (2.119)-(2.120) switch on ||P2 sigma|| = delta; the switch of (2.119)-(2.120) is used. Its
// ultimate bound (derived here as in Edwards and Spurgeon 1998, Chap. 3.7): inside the layer
//   V' <= -sigma^T sigma - 2 ||P2 sigma|| (k_s ||P2 sigma|| / delta - ||SB|| xi_M),
// negative once ||P2 sigma|| > delta' = delta ||SB|| xi_M / k_s, so V ends below delta'^2 / lambda_min(P2)
// and ||sigma|| <= delta' / lambda_min(P2).
// Implicit option (discretization.hpp), without a layer: on the nominal sigma' = Upsilon sigma - k_s nu,
// nu = P2 sigma / ||P2 sigma||, the step solves sigma+ = w - dt k_s nu with w = (I + dt Upsilon) sigma and
// nu at sigma+ (the unit ball if sigma+ = 0): nu = w / (dt k_s) if ||w|| <= dt k_s; otherwise, with
// P2 = V diag(l) V^T and w~ = V^T w, r = ||P2 sigma+|| is the root of sum_i (l_i w~_i / (r + dt k_s l_i))^2 = 1
// (safeguarded Newton on g^(-1/2) - 1, bracketed in (0, ||P2 w||]) and nu~_i = l_i w~_i / (r + dt k_s l_i).
// The numerics are SLICOT's (numerics/slicot.hpp).
#include <vector>

#include <Eigen/Core>

#include "numerics/discretization.hpp"
#include "core/records.hpp"

namespace smcv::controllers {

struct RegularForm {
  Eigen::MatrixXd T;            // orthogonal, z = T x (2.3)
  Eigen::MatrixXd A_bar, B_bar; // T A T^T, T B = [0; B2] (2.7)
};
// (2.3)-(2.7); throws core::InvalidParameter unless B is n x m with n > m and full column rank.
RegularForm regular_form(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

// S = [M  I] T, M from eig(A11 - A12 M) = poles (2.10): (n - m) poles, Hurwitz, conjugate pairs
// consecutive. Throws core::InvalidParameter naming the rule (a non-Hurwitz set, an uncontrollable
// (A11, A12) (Edwards and Spurgeon, Proposition 3.3)).
Eigen::MatrixXd sliding_surface_by_poles(const RegularForm& rf, const Eigen::VectorXcd& poles);
// S = [M  I] T with M = Q22^-1 (A12^T P + Q12^T) from the LQR problem (2.12)-(2.16), Q symmetric
// positive definite (2.11).
Eigen::MatrixXd sliding_surface_by_lqr(const RegularForm& rf, const Eigen::MatrixXd& Q);

struct UnitVectorParams {
  Eigen::MatrixXd A, B, S;      // the plant (2.1) and the surface (2.2)
  Eigen::MatrixXd Upsilon;      // m x m, Hurwitz (2.18)
  double xi_M = 0;              // (2.26), >= 0
  double gamma = 0;             // (2.25), > 0: k_s = ||SB|| xi_M + gamma
  double delta = 0;             // boundary layer (2.119), >= 0; 0: the discontinuous law
  numerics::Discretization discretization = numerics::Discretization::explicit_euler;   // implicit needs delta = 0
  double dt = 0;                // the sample time, > 0 for the implicit form
};

std::vector<core::Hypothesis> check(const UnitVectorParams& p);

class UnitVectorSmc {
 public:
  explicit UnitVectorSmc(const UnitVectorParams& p);   // throws core::InvalidParameter
  // u(x) of (2.17); no allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& x);
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const Eigen::MatrixXd& P2() const { return P2_; }
  double ks() const { return ks_; }
  // sigma^T P2 sigma (2.28) and the reaching-time bound (2.39) from sigma(t0) = S x0.
  double lyapunov(const Eigen::VectorXd& sigma) const;
  double reaching_time_bound(const Eigen::VectorXd& x0) const;
  // The boundary layer's ultimate bound on ||sigma|| (0 without a layer).
  double ultimate_sigma_bound() const;

 private:
  void implicit_unit_vector();
  UnitVectorParams p_;
  Eigen::MatrixXd SB_inv_, Kl_, P2_, V_;   // P2 = V diag(l_) V^T for the implicit form
  Eigen::VectorXd sigma_, Psigma_, u_, unit_, l_, w_, nu_;
  double ks_ = 0, lambda_min_ = 0;
};

// Integral SMC of Section 2.1.3 for a linear plant f(x) = A x, g(x) = B (2.105) with a nominal input
// u0 (given each step, e.g. an LQR law): sigma = G (x - x(t0)) + G z, z' = -(A x + B u0) (2.108)-(2.109),
// u = u0 + (G B)^-1 (Upsilon sigma - k_s phi(P2, sigma)) (2.110)-(2.114), k_s = ||GB|| xi_M + gamma
// (2.113), P2 from (2.112). sigma(t0) = 0: no reaching phase; z is integrated with the caller's step
// (explicit Euler, as the plant in the tests), so that sigma_{k+1} - sigma_k = dt G B (u_SMC + xi) exactly.
struct IntegralSmcParams {
  Eigen::MatrixXd A, B, G;      // G B nonsingular (2.110)
  Eigen::MatrixXd Upsilon;      // m x m, Hurwitz (2.112)
  double xi_M = 0;              // (2.113), >= 0
  double gamma = 0;             // (2.113), > 0
};

std::vector<core::Hypothesis> check(const IntegralSmcParams& p);

class IntegralSmc {
 public:
  IntegralSmc(const IntegralSmcParams& p, const Eigen::VectorXd& x0);   // throws core::InvalidParameter
  // u = u0 + u_SMC for the state x and the nominal input u0, then z advanced by dt; no allocation.
  const Eigen::VectorXd& step(const Eigen::VectorXd& x, const Eigen::VectorXd& u0, double dt);
  const Eigen::VectorXd& sigma() const { return sigma_; }
  const Eigen::VectorXd& u_smc() const { return u_smc_; }
  double ks() const { return ks_; }

 private:
  IntegralSmcParams p_;
  Eigen::MatrixXd GB_inv_, P2_;
  // [G; P2 G; (GB)^-1 Upsilon G; (GB)^-1 P2 G]: sigma, P2 sigma and the two terms of u_smc from one
  // product with f (2.108), (2.110)-(2.111).
  Eigen::MatrixXd stacked_;
  Eigen::MatrixXd AB_;          // [A B]: the nominal rate A x + B u0 of (2.109) from one product
  Eigen::VectorXd x0_, z_, sigma_, u_smc_, u_, f_, parts_, xu_;
  double ks_ = 0;
};

}  // namespace smcv::controllers
