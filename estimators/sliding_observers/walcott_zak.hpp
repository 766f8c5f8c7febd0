#pragma once
// The Walcott-Zak observer, Section 2.2.1 (Edwards and Spurgeon 1998, Chap. 6.2.4), for
// x' = A x + B u + B xi, ||xi|| <= xi_M, y = C x, p >= m (2.159)-(2.160), (2.163):
//   x^' = A x^ + B u - G y~ + P^-1 C^T F^T nu,  nu = -rho F y~ / ||F y~||  (0 at F y~ = 0)   (2.164)-(2.165)
// with A0 = A - G C stable, P > 0, C^T F^T = P B (2.167) and rho >= xi_M + eta (2.168).
// The design is the semidefinite feasibility problem the issue names, solved by CSDP (design/sdp.hpp):
//   find P = P^T, Y (= P G), s and w minimizing s + 1e-3 w with
//     I <= P <= s I,   A^T P + P A - C^T Y^T - Y C <= -I,   Y Y^T <= w I,   N^T P B = 0   (N spanning ker C),
// the equality being (2.167) with F eliminated (P B lies in range C^T exactly when N^T P B = 0; it is
// imposed by parameterizing P over that subspace, not as a pair of inequalities), then G = P^-1 Y and
// F^T = (C C^T)^-1 C P B. s bounds the condition number of P (the envelope below decays at 1 / (2 s)).
// The returned P, G, F are verified (P > 0, Q = -(A0^T P + P A0) > 0, ||C^T F^T - P B|| small); an
// infeasible LMI or a failed certificate is reported with CSDP's code and meaning.
// Convention: the thesis writes (2.166) as A0 P + P A0^T = -Q; the Lyapunov argument behind (2.164)
// (V = x~^T P x~, the injection P^-1 C^T F^T) needs A0^T P + P A0 = -Q, which is what is solved here.
// With (2.167), P^-1 C^T F^T = B: the injection acts through B, where the uncertainty enters.
// Error bound (sampled, explicit Euler at dt for plant and observer, computed before a run): with
// V = x~^T P x~, V+ <= q V + 2 dt^2 c2^2, q = 1 - dt lambda_min(Q) / lambda_max(P) + 2 dt^2
// ||P^1/2 A0||^2 / lambda_min(P), c2 = ||P^1/2 B|| (rho + xi_M), so
//   ||x~(k dt)||^2 <= (q^k V(0) + 2 dt^2 c2^2 / (1 - q)) / lambda_min(P).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::estimators {

struct WalcottZakParams {
  Eigen::MatrixXd A, B, C;   // (2.159)-(2.160) with M = B; p >= m
  double xi_M = 0;           // (2.163), >= 0
  double eta = 0;            // (2.168), > 0; rho = xi_M + eta
};

struct WalcottZakDesign {
  Eigen::MatrixXd P, G, F, Q;      // Q = -(A0^T P + P A0)
  double condition = 0;            // s: I <= P <= s I
  int csdp_code = -1;
  std::string csdp_meaning;
  core::Hypothesis hypothesis;     // "LMI (2.166)-(2.167) feasible", its detail naming t and CSDP's status
};

// Shapes, p >= m, B of full column rank, (A, C) observable, xi_M >= 0, eta > 0.
std::vector<core::Hypothesis> check(const WalcottZakParams& p);
// The SDP above (throws core::InvalidParameter when check() fails).
WalcottZakDesign design_walcott_zak(const WalcottZakParams& p);

class WalcottZakObserver {
 public:
  // Throws core::InvalidParameter when check() fails or the LMI is infeasible (naming CSDP's status).
  explicit WalcottZakObserver(const WalcottZakParams& p);
  void reset(const Eigen::VectorXd& x_hat0) { xh_ = x_hat0; }
  // One explicit Euler step of (2.164) over dt. No allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt);
  const Eigen::VectorXd& x_hat() const { return xh_; }
  const WalcottZakDesign& design() const { return d_; }
  double rho() const { return p_.xi_M + p_.eta; }
  // The bound above on ||x~(k dt)|| for ||x~(0)||_P^2 = V0, its constants computed once for dt.
  struct Envelope {
    double lambda_min = 0, q = 1, floor = 0;   // lambda_min(P), q, 2 dt^2 c2^2 / (1 - q) (q >= 1: no bound)
    double at(double V0, long k) const;
  };
  Envelope envelope(double dt) const;

 private:
  WalcottZakParams p_;
  WalcottZakDesign d_;
  Eigen::MatrixXd injection_;   // P^-1 C^T F^T
  Eigen::VectorXd xh_, ey_, fy_, dx_;
};

}  // namespace smcv::estimators
