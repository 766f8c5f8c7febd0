#include "estimators/sliding_observers/walcott_zak.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "numerics/sdp.hpp"
#include "core/errors.hpp"
#include "estimators/sliding_observers/output_coordinates.hpp"

namespace smcv::estimators {

using Eigen::MatrixXd;

namespace {

double eig_min(const MatrixXd& S) { return Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (S + S.transpose())).eigenvalues().minCoeff(); }
double eig_max(const MatrixXd& S) { return Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (S + S.transpose())).eigenvalues().maxCoeff(); }

MatrixXd sqrtm(const MatrixXd& S) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(S);
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

// A basis of the symmetric P with N^T P B = 0.
std::vector<MatrixXd> constrained_symmetric_basis(const MatrixXd& N, const MatrixXd& B) {
  const long n = B.rows();
  std::vector<MatrixXd> sym;
  for (long a = 0; a < n; ++a)
    for (long b = a; b < n; ++b) {
      MatrixXd E = MatrixXd::Zero(n, n);
      E(a, b) = E(b, a) = 1;
      sym.push_back(E);
    }
  const long rows = N.cols() * B.cols();
  std::vector<MatrixXd> basis;
  if (rows == 0) return sym;
  MatrixXd map(rows, static_cast<long>(sym.size()));
  for (std::size_t j = 0; j < sym.size(); ++j) {
    const MatrixXd image = N.transpose() * sym[j] * B;
    map.col(static_cast<long>(j)) = Eigen::Map<const Eigen::VectorXd>(image.data(), rows);
  }
  const MatrixXd K = null_space(map);
  for (long j = 0; j < K.cols(); ++j) {
    MatrixXd E = MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < sym.size(); ++i) E += K(static_cast<long>(i), j) * sym[i];
    basis.push_back(E);
  }
  return basis;
}

}  // namespace

std::vector<core::Hypothesis> check(const WalcottZakParams& p) {
  auto h = check_shapes(p.A, p.B, p.C, "(2.159)-(2.160)");
  if (!core::all_hold(h)) return h;
  h.push_back({"p >= m", "(2.164)", p.C.rows() >= p.B.cols(),
               fmt::format("p = {} outputs, m = {} inputs: the Walcott-Zak observer needs p >= m", p.C.rows(), p.B.cols())});
  h.push_back({"B full column rank", "(2.164)", numerical_rank(p.B) == p.B.cols(),
               fmt::format("rank B = {}, must be m = {}", numerical_rank(p.B), p.B.cols())});
  h.push_back(observable(p.A, p.C));
  h.push_back({"xi_M", "(2.163)", std::isfinite(p.xi_M) && p.xi_M >= 0, fmt::format("xi_M = {}, must be finite and >= 0", p.xi_M)});
  h.push_back(core::positive("eta", "(2.168)", p.eta, "eta"));
  return h;
}

WalcottZakDesign design_walcott_zak(const WalcottZakParams& p) {
  core::require_all(check(p));
  const long n = p.A.rows(), q = p.C.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const auto basis = constrained_symmetric_basis(null_space(p.C), p.B);
  // Variables: the coefficients of P, the entries of Y, s, w. Blocks: P >= I; s I - P >= 0;
  // -(A^T P + P A - C^T Y^T - Y C) - I >= 0; [w I, Y; Y^T, I] >= 0 (||Y||^2 <= w).
  const long d = static_cast<long>(basis.size()), ny = n * q, k = d + ny + 2;
  const MatrixXd Zn = MatrixXd::Zero(n, n), Zb = MatrixXd::Zero(n + q, n + q);
  numerics::LmiBlock lower{-I, {}, false}, upper{Zn, {}, false}, lyapunov{-I, {}, false}, gain{Zb, {}, false};
  gain.F0.bottomRightCorner(q, q) = MatrixXd::Identity(q, q);
  for (long j = 0; j < d; ++j) {
    const MatrixXd& E = basis[static_cast<std::size_t>(j)];
    lower.F.push_back(E);
    upper.F.push_back(-E);
    lyapunov.F.push_back(-(p.A.transpose() * E + E * p.A));
    gain.F.push_back(Zb);
  }
  for (long l = 0; l < q; ++l)
    for (long r = 0; r < n; ++r) {   // Y(r, l): Y C + C^T Y^T gains e_r C_l + C_l^T e_r^T
      MatrixXd E = Zn;
      E.row(r) += p.C.row(l);
      E.col(r) += p.C.row(l).transpose();
      lower.F.push_back(Zn);
      upper.F.push_back(Zn);
      lyapunov.F.push_back(E);
      MatrixXd g = Zb;
      g(r, n + l) = g(n + l, r) = 1;
      gain.F.push_back(g);
    }
  lower.F.push_back(Zn), upper.F.push_back(I), lyapunov.F.push_back(Zn), gain.F.push_back(Zb);   // s
  MatrixXd gw = Zb;
  gw.topLeftCorner(n, n) = I;
  lower.F.push_back(Zn), upper.F.push_back(Zn), lyapunov.F.push_back(Zn), gain.F.push_back(gw);   // w
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
  c(k - 2) = 1;      // minimize s (the condition number of P, which sets the envelope's rate)
  c(k - 1) = 1e-3;   // and, lightly, ||G|| through ||Y||
  const auto r = numerics::solve_lmi({lower, upper, lyapunov, gain}, c);

  WalcottZakDesign out;
  out.csdp_code = r.code;
  out.csdp_meaning = r.meaning;
  out.P = MatrixXd::Zero(n, n);
  for (long j = 0; j < d; ++j) out.P += r.y(j) * basis[static_cast<std::size_t>(j)];
  MatrixXd Y(n, q);
  for (long l = 0; l < q; ++l)
    for (long i = 0; i < n; ++i) Y(i, l) = r.y(d + l * n + i);
  out.condition = r.y(k - 2);
  const double pmin = eig_min(out.P);
  bool ok = r.solved() && pmin > 0;
  double residual = HUGE_VAL, qmin = -HUGE_VAL;
  if (ok) {
    out.G = out.P.inverse() * Y;
    const MatrixXd A0 = p.A - out.G * p.C;
    out.Q = -(A0.transpose() * out.P + out.P * A0);
    out.Q = 0.5 * (out.Q + out.Q.transpose());
    out.F = ((p.C * p.C.transpose()).inverse() * p.C * out.P * p.B).transpose();
    residual = (p.C.transpose() * out.F.transpose() - out.P * p.B).norm() / (1 + (out.P * p.B).norm());
    qmin = eig_min(out.Q);
    ok = qmin > 0 && residual < 1e-7;
  }
  out.hypothesis = {"LMI (2.166)-(2.167) feasible", "(2.166)-(2.167)", ok,
                    fmt::format("CSDP returned {} ({}); lambda_max(P) <= s = {:.4g}, lambda_min(P) = {:.4g}, lambda_min(Q) = {:.4g}, "
                                "||C^T F^T - P B|| / (1 + ||P B||) = {:.3g}; a solution needs the solver to succeed, P > 0, Q > 0 and the "
                                "residual below 1e-7 (it exists when rank CB = rank B and the invariant zeros of (A, B, C) are stable)",
                                r.code, r.meaning, out.condition, pmin, qmin, residual)};
  return out;
}

WalcottZakObserver::WalcottZakObserver(const WalcottZakParams& p) : p_(p), d_(design_walcott_zak(p)) {
  if (!d_.hypothesis.holds) throw core::InvalidParameter(d_.hypothesis.id + ": " + d_.hypothesis.detail + " (" + d_.hypothesis.equation + ")");
  injection_ = d_.P.inverse() * p.C.transpose() * d_.F.transpose();
  const long n = p.A.rows();
  xh_ = Eigen::VectorXd::Zero(n);
  ey_ = Eigen::VectorXd::Zero(p.C.rows());
  fy_ = Eigen::VectorXd::Zero(p.B.cols());
  dx_ = Eigen::VectorXd::Zero(n);
}

const Eigen::VectorXd& WalcottZakObserver::step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt) {
  ey_.noalias() = p_.C * xh_;
  ey_ -= y;
  fy_.noalias() = d_.F * ey_;
  const double norm = fy_.norm();
  if (norm > 0) fy_ *= -rho() / norm;   // nu (2.165)
  else fy_.setZero();
  dx_.noalias() = p_.A * xh_;
  dx_.noalias() += p_.B * u;
  dx_.noalias() -= d_.G * ey_;
  dx_.noalias() += injection_ * fy_;
  xh_ += dt * dx_;
  return xh_;
}

WalcottZakObserver::Envelope WalcottZakObserver::envelope(double dt) const {
  const MatrixXd A0 = p_.A - d_.G * p_.C;
  const MatrixXd S = sqrtm(d_.P);
  const double lmin = eig_min(d_.P), lmax = eig_max(d_.P);
  const double a = (S * A0).norm(), c2 = (S * p_.B).norm() * (rho() + p_.xi_M);   // Frobenius >= spectral
  const double q = 1 - dt * eig_min(d_.Q) / lmax + 2 * dt * dt * a * a / lmin;
  return {lmin, q, q < 1 ? 2 * dt * dt * c2 * c2 / (1 - q) : HUGE_VAL};
}

double WalcottZakObserver::Envelope::at(double V0, long k) const {
  if (!(q < 1)) return HUGE_VAL;
  return std::sqrt((std::pow(q, static_cast<double>(k)) * V0 + floor) / lambda_min);
}

}  // namespace smcv::estimators
