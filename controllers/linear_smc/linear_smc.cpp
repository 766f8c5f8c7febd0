#include "controllers/linear_smc/linear_smc.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <fmt/format.h>

#include "numerics/slicot.hpp"
#include "core/errors.hpp"

namespace smcv::controllers {

namespace {

Eigen::MatrixXd reversal(long n) { return Eigen::MatrixXd::Identity(n, n).rowwise().reverse(); }

bool hurwitz(const Eigen::MatrixXd& M) {
  return M.rows() == M.cols() && M.allFinite() && Eigen::EigenSolver<Eigen::MatrixXd>(M).eigenvalues().real().maxCoeff() < 0;
}

}  // namespace

RegularForm regular_form(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const long n = B.rows(), m = B.cols();
  if (A.rows() != n || A.cols() != n || !A.allFinite() || !B.allFinite())
    throw core::InvalidParameter(fmt::format("regular form (2.3)-(2.7): A is {}x{}, B is {}x{}, both finite, A n x n",
                                             A.rows(), A.cols(), n, m));
  if (!(m >= 1 && n > m)) throw core::InvalidParameter(fmt::format("regular form (2.4): needs n > m >= 1, n = {}, m = {}", n, m));
  // QL of B from the QR of the reversed matrix: B = J Q' R' J  =>  B = (J Q' J) (J R' J), J R' J = [0; L].
  const Eigen::MatrixXd Jn = reversal(n), Jm = reversal(m);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Jn * B * Jm);
  const Eigen::MatrixXd Q = Jn * Eigen::MatrixXd(qr.householderQ()) * Jn;
  RegularForm rf{Q.transpose(), Eigen::MatrixXd(), Eigen::MatrixXd()};
  rf.A_bar = rf.T * A * rf.T.transpose();
  rf.B_bar = rf.T * B;
  const Eigen::MatrixXd B2 = rf.B_bar.bottomRows(m);
  const double smallest = Eigen::JacobiSVD<Eigen::MatrixXd>(B2).singularValues().minCoeff();
  if (!(smallest > 1e-12 * (1 + B.norm())))
    throw core::InvalidParameter(fmt::format("regular form (2.4): B2 is singular (B has rank < m = {})", m));
  rf.B_bar.topRows(n - m).setZero();   // exactly zero by construction, up to rounding
  return rf;
}

Eigen::MatrixXd sliding_surface_by_poles(const RegularForm& rf, const Eigen::VectorXcd& poles) {
  const long n = rf.T.rows(), m = rf.B_bar.cols(), r = n - m;
  if (poles.size() != r)
    throw core::InvalidParameter(fmt::format("sliding surface (2.10): {} poles for the n - m = {} sliding states", poles.size(), r));
  for (long i = 0; i < r; ++i)
    if (!(poles(i).real() < 0))
      throw core::InvalidParameter(fmt::format("sliding surface (2.10): pole {} = {}{:+}i is not in the open left half plane",
                                               i, poles(i).real(), poles(i).imag()));
  const auto placed = numerics::place_poles(rf.A_bar.topLeftCorner(r, r), rf.A_bar.topRightCorner(r, m), poles);
  if (!placed.status.ok)
    throw core::InvalidParameter(fmt::format("sliding surface (2.10): (A11, A12) is not controllable: {} (Edwards and "
                                             "Spurgeon, Proposition 3.3)", placed.status.what));
  Eigen::MatrixXd S_bar(m, n);
  S_bar << -placed.F, Eigen::MatrixXd::Identity(m, m);   // A11 + A12 F = A11 - A12 M, M = -F
  return S_bar * rf.T;
}

Eigen::MatrixXd sliding_surface_by_lqr(const RegularForm& rf, const Eigen::MatrixXd& Q) {
  const long n = rf.T.rows(), m = rf.B_bar.cols(), r = n - m;
  if (Q.rows() != n || Q.cols() != n || !Q.allFinite() || (Q - Q.transpose()).norm() > 1e-12 * (1 + Q.norm()) ||
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues().minCoeff() <= 0)
    throw core::InvalidParameter(fmt::format("LQR surface (2.11): Q must be {}x{}, symmetric positive definite", n, n));
  const Eigen::MatrixXd Qb = rf.T * Q * rf.T.transpose();   // (2.15)
  const Eigen::MatrixXd Q11 = Qb.topLeftCorner(r, r), Q12 = Qb.topRightCorner(r, m), Q22 = Qb.bottomRightCorner(m, m);
  const Eigen::MatrixXd Q22i = Q22.inverse();
  const Eigen::MatrixXd A12 = rf.A_bar.topRightCorner(r, m);
  const Eigen::MatrixXd Qh = Q11 - Q12 * Q22i * Q12.transpose();                         // (2.12)
  const Eigen::MatrixXd Ah = rf.A_bar.topLeftCorner(r, r) - A12 * Q22i * Q12.transpose();  // (2.14)
  const auto care = numerics::solve_care(Ah, A12, 0.5 * (Qh + Qh.transpose()), Q22);
  if (!care.status.ok)
    throw core::InvalidParameter(fmt::format("LQR surface (2.16): {} ((A^, A12) must be controllable)", care.status.what));
  const Eigen::MatrixXd M = Q22i * (A12.transpose() * care.X + Q12.transpose());          // (2.13), (2.16) in (2.9)
  Eigen::MatrixXd S_bar(m, n);
  S_bar << M, Eigen::MatrixXd::Identity(m, m);
  return S_bar * rf.T;
}

std::vector<core::Hypothesis> check(const UnitVectorParams& p) {
  const long n = p.A.rows(), m = p.B.cols();
  const bool shapes = p.A.cols() == n && p.B.rows() == n && p.S.rows() == m && p.S.cols() == n && p.Upsilon.rows() == m &&
                      p.Upsilon.cols() == m && p.A.allFinite() && p.B.allFinite() && p.S.allFinite();
  const bool sb = shapes && Eigen::JacobiSVD<Eigen::MatrixXd>(p.S * p.B).singularValues().minCoeff() > 1e-12;
  return {{"A n x n, B n x m, S m x n, Upsilon m x m", "(2.1), (2.2)", shapes,
           fmt::format("A {}x{}, B {}x{}, S {}x{}, Upsilon {}x{}", p.A.rows(), p.A.cols(), p.B.rows(), m, p.S.rows(),
                       p.S.cols(), p.Upsilon.rows(), p.Upsilon.cols())},
          {"SB nonsingular", "(2.18), (2.20)", sb, "S B must be invertible"},
          {"Upsilon Hurwitz", "(2.18)", shapes && hurwitz(p.Upsilon), "every eigenvalue of Upsilon must have Re < 0"},
          {"xi_M >= 0", "(2.26)", std::isfinite(p.xi_M) && p.xi_M >= 0, fmt::format("xi_M = {}", p.xi_M)},
          {"gamma > 0", "(2.25)", std::isfinite(p.gamma) && p.gamma > 0, fmt::format("gamma = {}", p.gamma)},
          {"delta >= 0", "(2.119)", std::isfinite(p.delta) && p.delta >= 0, fmt::format("delta = {}", p.delta)},
          {"implicit: delta = 0 and dt > 0", "(2.23)",
           p.discretization == numerics::Discretization::explicit_euler || (p.delta == 0 && std::isfinite(p.dt) && p.dt > 0),
           fmt::format("delta = {}, dt = {}: the implicit form replaces the layer and needs the sample time", p.delta, p.dt)}};
}

UnitVectorSmc::UnitVectorSmc(const UnitVectorParams& p) : p_(p) {
  core::require_all(check(p));
  const long m = p.B.cols();
  const Eigen::MatrixXd SB = p.S * p.B;
  SB_inv_ = SB.inverse();
  Kl_ = SB_inv_ * (p.S * p.A - p.Upsilon * p.S);                       // (2.18)
  // (2.27) as the proof of (2.39) uses it, Upsilon^T P2 + P2 Upsilon = -I (printed: Upsilon P2 + P2 Upsilon^T,
  // the same for a symmetric Upsilon; for another one the printed P2 can be indefinite).
  const auto lyap = numerics::solve_lyapunov(p.Upsilon.transpose(), Eigen::MatrixXd::Identity(m, m));
  if (!lyap.status.ok) throw core::InvalidParameter("(2.27): " + lyap.status.what);
  P2_ = 0.5 * (lyap.X + lyap.X.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P2_);
  lambda_min_ = eig.eigenvalues().minCoeff();
  V_ = eig.eigenvectors();
  l_ = eig.eigenvalues();
  ks_ = SB.norm() * p.xi_M + p.gamma;                                  // (2.25), Frobenius as in (2.34)
  sigma_ = Psigma_ = u_ = unit_ = w_ = nu_ = Eigen::VectorXd::Zero(m);
}

// nu of the implicit unit vector (header): w_ holds w on entry.
void UnitVectorSmc::implicit_unit_vector() {
  const double c = p_.dt * ks_;
  if (w_.norm() <= c) {
    nu_ = w_ / c;
    return;
  }
  Psigma_.noalias() = V_.transpose() * w_;   // w~
  // phi(r) = g(r)^(-1/2) - 1 is increasing with phi(0) < 0 <= phi(||P2 w||) (g(r) <= ||P2 w||^2 / r^2) and
  // nearly linear for r >> dt k_s l_i: Newton on phi, kept inside the bracket by bisection. Its start,
  // r0 = ||a||  - c sum a_i^2 l_i / ||a||^2 (a_i = l_i w~_i), is g = 1 to first order in c l_i / r, and the
  // root itself when the l_i are equal.
  double lo = 0, hi = 0, weighted = 0;
  for (long i = 0; i < l_.size(); ++i) {
    const double a2 = l_(i) * l_(i) * Psigma_(i) * Psigma_(i);
    hi += a2;
    weighted += a2 * l_(i);
  }
  const double start = std::sqrt(hi) - c * weighted / hi;
  hi = std::sqrt(hi);
  double r = start > 0 && start < hi ? start : hi;
  for (int it = 0; it < 100; ++it) {
    double g = 0, dg = 0;
    for (long i = 0; i < l_.size(); ++i) {
      const double a = l_(i) * Psigma_(i), d = r + c * l_(i);
      g += a * a / (d * d);
      dg -= 2 * a * a / (d * d * d);
    }
    const double root_g = std::sqrt(g), phi = 1 / root_g - 1, dphi = -0.5 * dg / (g * root_g);
    (phi < 0 ? lo : hi) = r;
    if (std::abs(phi) <= 1e-15 || hi - lo <= 1e-15 * hi) break;
    const double newton = r - phi / dphi;
    r = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  for (long i = 0; i < l_.size(); ++i) unit_(i) = l_(i) * Psigma_(i) / (r + c * l_(i));
  nu_.noalias() = V_ * unit_;
}

const Eigen::VectorXd& UnitVectorSmc::step(const Eigen::VectorXd& x) {
  sigma_.noalias() = p_.S * x;
  u_.noalias() = -Kl_ * x;
  if (p_.discretization == numerics::Discretization::implicit) {
    w_ = sigma_;
    w_.noalias() += p_.dt * p_.Upsilon * sigma_;
    implicit_unit_vector();
    unit_.noalias() = SB_inv_ * nu_;
    u_ -= ks_ * unit_;
    return u_;
  }
  Psigma_.noalias() = P2_ * sigma_;
  const double norm = Psigma_.norm();
  if (norm > 0) {   // (2.23)-(2.24); inside a boundary layer (2.119) the unit vector is scaled down
    unit_.noalias() = SB_inv_ * Psigma_;
    u_ -= (ks_ / std::max(norm, p_.delta)) * unit_;
  }
  return u_;
}

double UnitVectorSmc::lyapunov(const Eigen::VectorXd& sigma) const { return sigma.dot(P2_ * sigma); }

double UnitVectorSmc::ultimate_sigma_bound() const {
  return p_.delta * (p_.S * p_.B).norm() * p_.xi_M / ks_ / lambda_min_;
}

double UnitVectorSmc::reaching_time_bound(const Eigen::VectorXd& x0) const {
  return std::sqrt(lyapunov(p_.S * x0)) / (p_.gamma * std::sqrt(lambda_min_));   // (2.39)
}

std::vector<core::Hypothesis> check(const IntegralSmcParams& p) {
  const long n = p.A.rows(), m = p.B.cols();
  const bool shapes = p.A.cols() == n && p.B.rows() == n && p.G.rows() == m && p.G.cols() == n && p.Upsilon.rows() == m &&
                      p.Upsilon.cols() == m && p.A.allFinite() && p.B.allFinite() && p.G.allFinite();
  const bool gb = shapes && Eigen::JacobiSVD<Eigen::MatrixXd>(p.G * p.B).singularValues().minCoeff() > 1e-12;
  return {{"A n x n, B n x m, G m x n, Upsilon m x m", "(2.105), (2.108)", shapes,
           fmt::format("A {}x{}, B {}x{}, G {}x{}, Upsilon {}x{}", p.A.rows(), p.A.cols(), p.B.rows(), m, p.G.rows(),
                       p.G.cols(), p.Upsilon.rows(), p.Upsilon.cols())},
          {"G B nonsingular", "(2.110)", gb, "G g(x) = G B must be invertible"},
          {"Upsilon Hurwitz", "(2.112)", shapes && hurwitz(p.Upsilon), "every eigenvalue of Upsilon must have Re < 0"},
          {"xi_M >= 0", "(2.113)", std::isfinite(p.xi_M) && p.xi_M >= 0, fmt::format("xi_M = {}", p.xi_M)},
          {"gamma > 0", "(2.113)", std::isfinite(p.gamma) && p.gamma > 0, fmt::format("gamma = {}", p.gamma)}};
}

IntegralSmc::IntegralSmc(const IntegralSmcParams& p, const Eigen::VectorXd& x0) : p_(p), x0_(x0) {
  core::require_all(check(p));
  if (x0.size() != p.A.rows() || !x0.allFinite())
    throw core::InvalidParameter(fmt::format("(2.108): x(t0) has {} entries, n = {}", x0.size(), p.A.rows()));
  const long n = p.A.rows(), m = p.B.cols();
  const Eigen::MatrixXd GB = p.G * p.B;
  GB_inv_ = GB.inverse();
  // (2.112) as the reaching argument uses it, Upsilon^T P2 + P2 Upsilon = -I (printed transposed, see (2.27)).
  const auto lyap = numerics::solve_lyapunov(p.Upsilon.transpose(), Eigen::MatrixXd::Identity(m, m));
  if (!lyap.status.ok) throw core::InvalidParameter("(2.112): " + lyap.status.what);
  P2_ = 0.5 * (lyap.X + lyap.X.transpose());
  ks_ = GB.norm() * p.xi_M + p.gamma;   // (2.113)
  z_ = Eigen::VectorXd::Zero(n);
  f_ = Eigen::VectorXd::Zero(n);
  sigma_ = u_smc_ = u_ = Eigen::VectorXd::Zero(m);
  stacked_.resize(4 * m, n);
  stacked_ << p.G, P2_ * p.G, GB_inv_ * p.Upsilon * p.G, GB_inv_ * P2_ * p.G;
  parts_ = Eigen::VectorXd::Zero(4 * m);
  AB_.resize(n, n + m);
  AB_ << p.A, p.B;
  xu_ = Eigen::VectorXd::Zero(n + m);
}

const Eigen::VectorXd& IntegralSmc::step(const Eigen::VectorXd& x, const Eigen::VectorXd& u0, double dt) {
  const long m = sigma_.size();
  f_ = x - x0_ + z_;
  parts_.noalias() = stacked_ * f_;
  sigma_ = parts_.head(m);                                   // (2.108)
  const double norm = parts_.segment(m, m).norm();           // ||P2 sigma||
  // (2.110)-(2.111): (GB)^-1 (Upsilon sigma - k_s P2 sigma / ||P2 sigma||)
  u_smc_ = parts_.segment(2 * m, m);
  if (norm > 0) u_smc_ -= (ks_ / norm) * parts_.tail(m);
  u_ = u0 + u_smc_;                                          // (2.114)
  xu_.head(x.size()) = x, xu_.tail(m) = u0;
  f_.noalias() = AB_ * xu_;                                  // A x + B u0
  z_ -= dt * f_;                                             // (2.109)
  return u_;
}

}  // namespace smcv::controllers
