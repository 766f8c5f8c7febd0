#include "controllers/linear_smc/integral_tracking.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "numerics/slicot.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "core/errors.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const IntegralTrackingParams& p) {
  const long n = p.A.rows(), m = p.B.cols();
  const bool shapes = n > m && m >= 1 && p.A.cols() == n && p.B.rows() == n && p.Cr.rows() == m && p.Cr.cols() == n &&
                      p.Upsilon.rows() == m && p.Upsilon.cols() == m && p.poles.size() == n && p.A.allFinite() &&
                      p.B.allFinite() && p.Cr.allFinite() && p.Upsilon.allFinite() && p.poles.allFinite();
  std::vector<core::Hypothesis> h{{"A n x n, B n x m, C_r m x n, Upsilon m x m, n poles", "(2.40), (2.55)", shapes,
                                   fmt::format("A {}x{}, B {}x{}, C_r {}x{}, Upsilon {}x{}, {} poles", p.A.rows(), p.A.cols(),
                                               p.B.rows(), m, p.Cr.rows(), p.Cr.cols(), p.Upsilon.rows(), p.Upsilon.cols(),
                                               p.poles.size())}};
  if (!shapes) return h;
  const auto zeros = numerics::invariant_zeros(p.A, p.B, p.Cr, Eigen::MatrixXd::Zero(m, m));
  double nearest = HUGE_VAL;
  for (long i = 0; i < zeros.zeros.size(); ++i) nearest = std::min(nearest, std::abs(zeros.zeros(i)));
  h.push_back({"no invariant zero at the origin", "(2.55), Edwards and Spurgeon Lemma 4.1",
               zeros.status.ok && nearest > 1e-9 * (1 + p.A.norm()),
               zeros.status.ok ? fmt::format("the invariant zero nearest the origin is at distance {:.3g}", nearest)
                               : zeros.status.what});
  bool left = true;
  for (long i = 0; i < n; ++i) left &= p.poles(i).real() < 0;
  h.push_back({"poles in the open left half plane", "(2.55)", left, "every requested pole must have Re < 0"});
  h.push_back({"Upsilon Hurwitz", "(2.56)", Eigen::EigenSolver<Eigen::MatrixXd>(p.Upsilon).eigenvalues().real().maxCoeff() < 0,
               "every eigenvalue of Upsilon must have Re < 0"});
  h.push_back({"xi_M >= 0", "(2.57)", std::isfinite(p.xi_M) && p.xi_M >= 0, fmt::format("xi_M = {}", p.xi_M)});
  h.push_back({"gamma > 0", "(2.57)", std::isfinite(p.gamma) && p.gamma > 0, fmt::format("gamma = {}", p.gamma)});
  return h;
}

IntegralTrackingSmc::IntegralTrackingSmc(const IntegralTrackingParams& p) : p_(p) {
  core::require_all(check(p));
  const long n = p.A.rows(), m = p.B.cols();
  const RegularForm rf = regular_form(p.A, p.B);   // (2.41)-(2.43)
  T_ = rf.T;
  const Eigen::MatrixXd Cb = p.Cr * rf.T.transpose();
  Eigen::MatrixXd As(m + n, m + n);   // A* (2.47), (2.51)
  As.setZero();
  As.topRightCorner(m, n) = -Cb;
  As.bottomRightCorner(n, n) = rf.A_bar;
  // zeta1 = (mu, z1) in R^n, zeta2 = z2 in R^m (2.50).
  const Eigen::MatrixXd A11 = As.topLeftCorner(n, n);
  A12s_ = As.topRightCorner(n, m);
  const auto placed = numerics::place_poles(A11, A12s_, p.poles);
  if (!placed.status.ok)
    throw core::InvalidParameter(fmt::format("integral tracking (2.55): (A*11, A*12) is not controllable: {}", placed.status.what));
  const Eigen::MatrixXd M = -placed.F;   // A*11 - A*12 M = A*11 + A*12 F
  As_ = A11 - A12s_ * M;
  S_.resize(m, m + n);
  S_ << M, Eigen::MatrixXd::Identity(m, m);   // (2.53)-(2.54), S2 = I
  N1_ = Eigen::MatrixXd::Zero(n, m);
  N1_.topRows(m).setIdentity();
  const Eigen::MatrixXd B2 = rf.B_bar.bottomRows(m);
  const Eigen::MatrixXd B2_inv = B2.inverse();
  // (2.27) as the proof of (2.39) uses it, Upsilon^T P2 + P2 Upsilon = -I (printed transposed).
  const auto lyap = numerics::solve_lyapunov(p.Upsilon.transpose(), Eigen::MatrixXd::Identity(m, m));
  if (!lyap.status.ok) throw core::InvalidParameter("(2.27): " + lyap.status.what);
  P2_ = 0.5 * (lyap.X + lyap.X.transpose());
  lambda_min_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P2_).eigenvalues().minCoeff();
  ks_ = B2.norm() * p.xi_M + p.gamma;   // (2.57), Frobenius as (2.25)
  zeta_ = Eigen::VectorXd::Zero(m + n);
  sigma_ = Psigma_ = u_ = Eigen::VectorXd::Zero(m);
  // (2.56) regrouped: u = -B2^-1 (S A* - Upsilon S) zeta - B2^-1 S1 N1 w - (k_s / ||P2 sigma||) B2^-1 P2 sigma.
  stacked_.resize(4 * m, m + n);
  stacked_ << S_, P2_ * S_, -B2_inv * (S_ * As - p.Upsilon * S_), B2_inv * P2_ * S_;
  reference_ = -B2_inv * (M * N1_);
  TC_.resize(n + m, n);
  TC_ << T_, p.Cr;
  parts_ = Eigen::VectorXd::Zero(4 * m);
  tc_ = Eigen::VectorXd::Zero(n + m);
}

const Eigen::VectorXd& IntegralTrackingSmc::step(const Eigen::VectorXd& x, const Eigen::VectorXd& w, double dt) {
  const long m = p_.B.cols();
  const long n = p_.A.rows();
  tc_.noalias() = TC_ * x;                       // z = T x (2.41), y_r = C_r x (2.40)
  zeta_.tail(n) = tc_.head(n);
  parts_.noalias() = stacked_ * zeta_;
  sigma_ = parts_.head(m);                       // (2.53)
  Psigma_ = parts_.segment(m, m);
  const double norm = Psigma_.norm();
  u_ = parts_.segment(2 * m, m);                 // (2.56), phi(P2, sigma) (2.24)
  u_.noalias() += reference_ * w;
  if (norm > 0) u_ -= (ks_ / norm) * parts_.tail(m);
  zeta_.head(m) += dt * (w - tc_.tail(m));       // (2.46)
  return u_;
}

double IntegralTrackingSmc::reaching_time_bound(const Eigen::VectorXd& x0) const {
  Eigen::VectorXd zeta(zeta_.size());
  zeta.head(p_.B.cols()).setZero();
  zeta.tail(p_.A.rows()) = T_ * x0;
  const Eigen::VectorXd s = S_ * zeta;
  return std::sqrt(lyapunov(s)) / (p_.gamma * std::sqrt(lambda_min_));   // (2.39)
}

}  // namespace smcv::controllers
