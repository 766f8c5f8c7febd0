#include "controllers/higher_order_smc/super_twisting.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

#include "numerics/slicot.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

namespace {

double lambda_max(const Eigen::Matrix2d& M) {   // symmetric 2 x 2
  const double mean = 0.5 * (M(0, 0) + M(1, 1)), half = 0.5 * (M(0, 0) - M(1, 1));
  return mean + std::hypot(half, 0.5 * (M(0, 1) + M(1, 0)));
}

Eigen::Matrix2d zeta_matrix(const SuperTwistingParams& p, double gamma) {
  Eigen::Matrix2d A;
  A << -0.5 * gamma * p.lambda, 0.5, -gamma * p.alpha, 0;
  return A;
}

// -lambda_max(M) at the worse end of [gamma_m, gamma_M] for this P and tau.
double margin(const SuperTwistingParams& p, const SuperTwistingPlantBounds& b, const Eigen::Matrix2d& P, double tau) {
  const Eigen::Vector2d Pb = P.col(1);
  double worst = HUGE_VAL;
  for (double gamma : {b.gamma_m, b.gamma_M}) {
    const Eigen::Matrix2d A = zeta_matrix(p, gamma);
    Eigen::Matrix2d M = A.transpose() * P + P * A + Pb * Pb.transpose() / tau;
    M(0, 0) += tau * b.psi_dot_M * b.psi_dot_M;
    worst = std::min(worst, -lambda_max(M));
  }
  return worst;
}

// The best tau by golden section on log tau: -lambda_max(M) is concave in tau (M is convex in tau),
// the minimum of two concave functions is concave, so the search is unimodal.
std::pair<double, double> best_tau(const SuperTwistingParams& p, const SuperTwistingPlantBounds& b,
                                   const Eigen::Matrix2d& P) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double lo = -14, hi = 14;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = margin(p, b, P, std::exp(x1)), f2 = margin(p, b, P, std::exp(x2));
  for (int it = 0; it < 90; ++it) {
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = margin(p, b, P, std::exp(x2));
    } else {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = margin(p, b, P, std::exp(x1));
    }
  }
  return f1 > f2 ? std::pair{std::exp(x1), f1} : std::pair{std::exp(x2), f2};
}

}  // namespace

std::vector<core::Hypothesis> check(const SuperTwistingParams& p) {
  using core::positive;
  return {positive("lambda > 0", "(2.133)", p.lambda, "lambda"), positive("alpha > 0", "(2.134)", p.alpha, "alpha")};
}

SuperTwisting::SuperTwisting(const SuperTwistingParams& p, double u1_0) : p_(p), u1_(u1_0) {
  core::require_all(check(p));
  core::require_finite("u1(t0)", u1_0, "(2.134)");
}

double SuperTwisting::step(double sigma, double dt) {
  if (p_.discretization == numerics::Discretization::explicit_euler) {
    const double u = -p_.lambda * std::sqrt(std::abs(sigma)) * core::sgn(sigma) + u1_;   // (2.133)
    u1_ -= dt * p_.alpha * core::sgn(sigma);                            // (2.134)
    return u;
  }
  // Implicit: s = sigma + dt u1 is where the nominal step lands without the new terms. If
  // |s| <= alpha dt^2 the inclusion is solved by sigma+ = 0 (Sgn(0) = [-1, 1] absorbs s); otherwise
  // sigma+ = sgn(s) r^2 with r^2 + dt lambda r + dt^2 alpha = |s|, r >= 0.
  const double s = sigma + dt * u1_;
  if (std::abs(s) <= p_.alpha * dt * dt) {
    u1_ = -sigma / dt;
    return u1_;
  }
  const double c = std::abs(s) - p_.alpha * dt * dt, r = 0.5 * (-dt * p_.lambda + std::sqrt(dt * dt * p_.lambda * p_.lambda + 4 * c));
  u1_ -= dt * p_.alpha * core::sgn(s);
  return -p_.lambda * r * core::sgn(s) + u1_;
}

SuperTwistingCertificate certify_super_twisting(const SuperTwistingParams& p, const SuperTwistingPlantBounds& b) {
  core::require_all(check(p));
  if (!(std::isfinite(b.gamma_m) && b.gamma_m > 0))
    throw core::InvalidParameter("gamma_m", b.gamma_m, "must be finite and > 0", "(2.132)");
  if (!(std::isfinite(b.gamma_M) && b.gamma_M >= b.gamma_m))
    throw core::InvalidParameter("gamma_M", b.gamma_M, fmt::format("must be finite and >= gamma_m = {}", b.gamma_m), "(2.132)");
  if (!(std::isfinite(b.psi_dot_M) && b.psi_dot_M >= 0))
    throw core::InvalidParameter("psi_dot_M", b.psi_dot_M, "must be finite and >= 0 (the bound on |Psi'|)", "(2.132)");
  SuperTwistingCertificate best;
  best.eps = -HUGE_VAL;
  for (double gamma_ref : {b.gamma_m, 0.5 * (b.gamma_m + b.gamma_M), b.gamma_M})
    for (double q : {1e-2, 1e-1, 0.3, 1.0, 3.0, 10.0, 1e2}) {
      const auto lyap = numerics::solve_lyapunov(zeta_matrix(p, gamma_ref).transpose(), Eigen::Vector2d(1, q).asDiagonal().toDenseMatrix());
      if (!lyap.status.ok) continue;
      Eigen::Matrix2d P = 0.5 * (lyap.X + lyap.X.transpose());
      P /= lambda_max(P);
      if (!(P.determinant() > 0)) continue;
      const auto [tau, eps] = best_tau(p, b, P);
      if (eps > best.eps) best.P = P, best.tau = tau, best.eps = eps;
    }
  best.holds = best.eps > 0;
  best.hypothesis = {"super-twisting Lyapunov condition", "(2.133)-(2.134)", best.holds,
                     fmt::format("lambda = {}, alpha = {}, Gamma in [{}, {}], |Psi'| <= {}: the best margin of "
                                 "A^T P + P A + P b b^T P / tau + tau L^2 e1 e1^T <= -eps I is eps = {:.4g} "
                                 "(Moreno and Osorio 2012's quadratic form), must be > 0",
                                 p.lambda, p.alpha, b.gamma_m, b.gamma_M, b.psi_dot_M, best.eps),
                     "raise alpha above psi_dot_M / gamma_m and lambda with it"};
  return best;
}

double super_twisting_convergence_time(const SuperTwistingCertificate& c, double sigma0, double z0) {
  const Eigen::Vector2d zeta(core::signed_pow(sigma0, 0.5), z0);
  return 2 * std::sqrt(zeta.dot(c.P * zeta)) / c.eps;   // lambda_max(P) = 1
}

}  // namespace smcv::controllers
