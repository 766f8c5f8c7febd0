#include "estimators/sliding_observers/edwards_spurgeon.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <fmt/format.h>

#include "numerics/slicot.hpp"
#include "core/errors.hpp"
#include "estimators/sliding_observers/output_coordinates.hpp"

namespace smcv::estimators {

using Eigen::MatrixXd;

namespace {

double spectral(const MatrixXd& X) {
  return X.size() ? Eigen::JacobiSVD<MatrixXd>(X).singularValues()(0) : 0.0;
}

}  // namespace

std::vector<core::Hypothesis> check(const EdwardsSpurgeonParams& p) {
  auto h = check_shapes(p.A, p.M, p.C, "(2.159)-(2.160)", "M");
  if (!core::all_hold(h)) return h;
  const long n = p.A.rows(), q = p.M.cols(), pp = p.C.rows();
  h.push_back({"B", "(2.159)", p.B.rows() == n && p.B.allFinite(), fmt::format("B is {} x {}, must have n = {} rows", p.B.rows(), p.B.cols(), n)});
  h.push_back({"q <= p < n", "(2.169)", q <= pp && pp < n, fmt::format("q = {}, p = {}, n = {}: need q <= p < n", q, pp, n)});
  h.push_back({"M full column rank", "(2.169)", numerical_rank(p.M) == q, fmt::format("rank M = {}, must be q = {}", numerical_rank(p.M), q)});
  if (!core::all_hold(h)) return h;
  const int rank_cm = numerical_rank(p.C * p.M);
  h.push_back({"rank(CM) = q", "(2.173)", rank_cm == q,
               fmt::format("rank(C M) = {}, must be q = {} (the uncertainty must reach the outputs at relative degree one)", rank_cm, q)});
  const auto z = numerics::invariant_zeros(p.A, p.M, p.C, MatrixXd::Zero(pp, q));
  std::string zeros;
  bool stable = z.status.ok;
  for (long i = 0; i < z.zeros.size(); ++i) {
    zeros += fmt::format("{}{:.4g}{:+.4g}i", i ? ", " : "", z.zeros(i).real(), z.zeros(i).imag());
    stable &= z.zeros(i).real() < 0;
  }
  h.push_back({"invariant zeros stable", "(2.174)-(2.175)", stable,
               z.status.ok ? fmt::format("invariant zeros of (A, M, C): {{{}}}, all must have real part < 0", zeros)
                           : fmt::format("AB08ND failed: {}", z.status.what)});
  bool poles = p.poles.size() == pp && p.poles.allFinite() && (p.poles.array() < 0).all();
  h.push_back({"poles", "(2.177)", poles, fmt::format("{} poles of A_s22 given, must be p = {} finite values < 0", p.poles.size(), pp)});
  const bool e1p = p.e1_poles.size() == 0 || (p.e1_poles.size() == n - pp && p.e1_poles.allFinite() && (p.e1_poles.array() < 0).all());
  h.push_back({"e1_poles", "(2.176)", e1p, fmt::format("{} poles of A_bar11 given, must be empty or n - p = {} values < 0", p.e1_poles.size(), n - pp)});
  h.push_back(core::positive("rho", "(2.172)", p.rho, "rho"));
  h.push_back({"delta", "(2.180)", std::isfinite(p.delta) && p.delta >= 0, fmt::format("delta = {}, must be finite and >= 0", p.delta)});
  return h;
}

EdwardsSpurgeonObserver::EdwardsSpurgeonObserver(const EdwardsSpurgeonParams& p) : p_(p) {
  core::require_all(check(p));
  const long n = p.A.rows(), pp = p.C.rows(), q = p.M.cols(), k = n - pp;
  const auto oc = output_coordinates(p.C);
  MatrixXd T = oc.T;
  MatrixXd Mc = T * p.M;
  // T_b: zero the top block of M.
  const MatrixXd M2 = Mc.bottomRows(pp);
  const MatrixXd M2pinv = (M2.transpose() * M2).inverse() * M2.transpose();
  MatrixXd Tb = MatrixXd::Identity(n, n);
  Tb.topRightCorner(k, pp) = -Mc.topRows(k) * M2pinv;
  T = Tb * T;
  // T_r: rotate the outputs so that only the last q see xi (R M2 = [0; M0]).
  const Eigen::HouseholderQR<MatrixXd> qr(M2);
  const MatrixXd Qf = qr.householderQ();
  R_ = MatrixXd(pp, pp);
  R_.topRows(pp - q) = Qf.rightCols(pp - q).transpose();
  R_.bottomRows(q) = Qf.leftCols(q).transpose();
  MatrixXd Tr = MatrixXd::Identity(n, n);
  Tr.bottomRightCorner(pp, pp) = R_;
  T = Tr * T;
  // T_L: A11 + L0 A211 stable with L = [L0 0].
  MatrixXd Ab = T * p.A * T.inverse();
  MatrixXd L = MatrixXd::Zero(k, pp);
  if (pp > q) {
    const MatrixXd A11 = Ab.topLeftCorner(k, k), A211 = Ab.block(k, 0, pp - q, k);
    if (p.e1_poles.size()) {
      const auto placed = numerics::place_poles(A11.transpose(), A211.transpose(), p.e1_poles.cast<std::complex<double>>());
      if (!placed.status.ok)
        throw core::InvalidParameter(fmt::format("e1_poles: {}: {} (2.176)", placed.status.routine, placed.status.what));
      L.leftCols(pp - q) = placed.F.transpose();
    } else {
      const auto care = numerics::solve_care(A11.transpose(), A211.transpose(), MatrixXd::Identity(k, k),
                                           MatrixXd::Identity(pp - q, pp - q));
      if (!care.status.ok)
        throw core::InvalidParameter(fmt::format("invariant zeros stable: {}: {} (2.176)", care.status.routine, care.status.what));
      L.leftCols(pp - q) = -care.K.transpose();
    }
  }
  MatrixXd TL = MatrixXd::Identity(n, n);
  TL.topRightCorner(k, pp) = L;
  T_ = TL * T;
  const MatrixXd Tinv = T_.inverse();
  A_bar_ = T_ * p.A * Tinv;
  M2c_ = (T_ * p.M).bottomRows(pp);
  const MatrixXd As22 = p.poles.asDiagonal();
  MatrixXd gl(n, pp), gn = MatrixXd::Zero(n, pp);
  gl << A_bar_.topRightCorner(k, pp), A_bar_.bottomRightCorner(pp, pp) - As22;   // (2.177)
  gn.bottomRows(pp) = MatrixXd::Identity(pp, pp);
  Gl_ = Tinv * gl * R_;   // acting on y~ = R^T e_y: (2.177) written for C T^-1 = [0 I]
  Gn_ = Tinv * gn;
  const auto l2 = numerics::solve_lyapunov(As22, MatrixXd::Identity(pp, pp));   // (2.178)
  const auto l1 = numerics::solve_lyapunov(A_bar_.topLeftCorner(k, k).transpose(), MatrixXd::Identity(k, k));
  if (!l2.status.ok || !l1.status.ok)
    throw core::InvalidParameter(fmt::format("poles: SB03MD: {} (2.178)", l2.status.ok ? l1.status.what : l2.status.what));
  P2_ = l2.X;
  P1_ = l1.X;
  M_norm_ = spectral(p.M);
  fault_map_ = (M2c_.transpose() * M2c_).inverse() * M2c_.transpose();
  xh_ = Eigen::VectorXd::Zero(n);
  ytil_ = Eigen::VectorXd::Zero(pp);
  ey_ = Eigen::VectorXd::Zero(pp);
  nu_ = Eigen::VectorXd::Zero(pp);
  xi_hat_ = Eigen::VectorXd::Zero(q);
  dx_ = Eigen::VectorXd::Zero(n);
}

const Eigen::VectorXd& EdwardsSpurgeonObserver::step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt) {
  ytil_.noalias() = p_.C * xh_;
  ytil_ -= y;
  ey_.noalias() = R_ * ytil_;
  nu_.noalias() = P2_ * ey_;
  const double s = nu_.norm();
  const double gain = p_.rho * M_norm_;
  if (p_.delta > 0) nu_ *= -gain / (s + p_.delta);   // nu_delta (2.180)
  else if (s > 0) nu_ *= -gain / s;                  // (2.172)
  else nu_.setZero();
  xi_hat_.noalias() = fault_map_ * nu_;
  dx_.noalias() = p_.A * xh_;
  dx_.noalias() += p_.B * u;
  dx_.noalias() -= Gl_ * ytil_;
  dx_.noalias() += Gn_ * nu_;
  xh_ += dt * dx_;
  return xh_;
}

double EdwardsSpurgeonObserver::required_rho(double e1_sup, double xi_M, double eta) const {
  const long k = A_bar_.rows() - P2_.rows();
  return (spectral(A_bar_.bottomLeftCorner(P2_.rows(), k)) * e1_sup + spectral(M2c_) * xi_M) / M_norm_ + eta;
}

double EdwardsSpurgeonObserver::reaching_time_bound(const Eigen::VectorXd& e_y0, double eta) const {
  const double lmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(P2_).eigenvalues().minCoeff();
  return std::sqrt(e_y0.dot(P2_ * e_y0)) / (eta * M_norm_ * std::sqrt(lmin));
}

double EdwardsSpurgeonObserver::reconstruction_bound(double xi_M, double e1_norm) const {
  const long k = A_bar_.rows() - P2_.rows();
  const double r = spectral(M2c_) * xi_M / (p_.rho * M_norm_);
  if (!(r < 1)) return HUGE_VAL;
  const double s_max = p_.delta * r / (1 - r);
  const double lmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(P2_).eigenvalues().minCoeff();
  return spectral(fault_map_) * (spectral(MatrixXd(p_.poles.asDiagonal())) * s_max / lmin +
                                 spectral(A_bar_.bottomLeftCorner(P2_.rows(), k)) * e1_norm);
}

}  // namespace smcv::estimators
