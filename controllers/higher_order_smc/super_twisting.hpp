#pragma once
// The super-twisting controller of Section 2.1.5 (Levant 1993) for a first-order description
//   sigma' = Psi + Gamma u                                                              (2.132)
//   u = -lambda |sigma|^(1/2) sgn(sigma) + u1,  u1' = -alpha sgn(sigma)                 (2.133)-(2.134)
// The thesis asks for lambda and alpha "sufficiently large" (Shtessel et al. 2014; Levant 1993). The
// sufficient condition checked here is the quadratic strict-Lyapunov argument of Moreno and Osorio
// (2012, "Strict Lyapunov functions for the super-twisting algorithm", IEEE TAC 57(4)), evaluated
// numerically in super_twisting.cpp rather than transcribed: with z = Psi + Gamma u1 and Gamma constant,
//   sigma' = -k1 |sigma|^(1/2) sgn(sigma) + z,  z' = -k2 sgn(sigma) + rho,  k1 = Gamma lambda,
//   k2 = Gamma alpha, rho = Psi', |rho| <= L;
// zeta = (|sigma|^(1/2) sgn(sigma), z) obeys zeta' = (A zeta + b |zeta1| rho) / |zeta1| with
// A = [-k1/2, 1/2; -k2, 0], b = (0, 1). For V = zeta^T P zeta, Young's inequality with any tau > 0 gives
//   V' <= zeta^T M zeta / |zeta1|,  M = A^T P + P A + P b b^T P / tau + tau L^2 e1 e1^T,
// so M <= -eps I implies V' <= -eps ||zeta|| <= -eps sqrt(V / lambda_max(P)) and zeta reaches zero within
//   T = 2 sqrt(V(t0) lambda_max(P)) / eps.
// M is affine in Gamma for fixed (P, tau), so its largest eigenvalue is convex along [Gamma_m, Gamma_M]:
// M <= -eps I at both ends holds on the whole interval. The condition needs Gamma constant (unknown in
// [Gamma_m, Gamma_M]); a state-dependent Gamma adds Gamma' u1 to z' and is outside it.
//
// Discretization (beyond the thesis): explicit Euler of (2.133)-(2.134) (the default),
// or the implicit one-step inclusion (discretization.hpp) on the nominal sigma' = u: sigma+ = sigma + dt u, u1+ = u1 - dt alpha Sgn(sigma+),
// u = -lambda |sigma+|^(1/2) sgn(sigma+) + u1+, solved in closed form in super_twisting.cpp. The
// prediction omits Psi, so under a constant Psi the sampled sigma settles at dt Psi without oscillating
// (Seeber and Andritsch 2025, Automatica 173, modify the sliding variable to remove that offset).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "numerics/discretization.hpp"
#include "core/records.hpp"

namespace smcv::controllers {

struct SuperTwistingParams {
  double lambda = 0, alpha = 0;   // (2.133)-(2.134), > 0
  numerics::Discretization discretization = numerics::Discretization::explicit_euler;
};

// lambda > 0, alpha > 0 (2.133)-(2.134).
std::vector<core::Hypothesis> check(const SuperTwistingParams& p);

class SuperTwisting {
 public:
  explicit SuperTwisting(const SuperTwistingParams& p, double u1_0 = 0);   // throws core::InvalidParameter
  // u for the sampled sigma, held over dt; u1 advances by one step. No allocation, no exceptions.
  double step(double sigma, double dt);
  double u1() const { return u1_; }

 private:
  SuperTwistingParams p_;
  double u1_ = 0;
};

// The plant class the condition covers: Gamma constant in [gamma_m, gamma_M], |Psi'| <= psi_dot_M.
struct SuperTwistingPlantBounds {
  double gamma_m = 0, gamma_M = 0, psi_dot_M = 0;
};

struct SuperTwistingCertificate {
  bool holds = false;
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  double tau = 0, eps = 0;        // M <= -eps I at gamma_m and gamma_M
  core::Hypothesis hypothesis;    // the condition as a Hypothesis, its detail naming the numbers
};

// The largest eps over tau > 0 and a small family of P (Lyapunov solutions of A(Gamma)^T P + P A = -diag(1, q),
// SLICOT SB03MD), P normalized to lambda_max(P) = 1. Throws core::InvalidParameter on non-finite or
// non-positive bounds (gamma_m <= gamma_M, psi_dot_M >= 0).
SuperTwistingCertificate certify_super_twisting(const SuperTwistingParams& p, const SuperTwistingPlantBounds& b);

// T = 2 sqrt(V(t0) lambda_max(P)) / eps for sigma(t0) and z(t0) = Psi(t0) + Gamma u1(t0).
double super_twisting_convergence_time(const SuperTwistingCertificate& c, double sigma0, double z0);

}  // namespace smcv::controllers
