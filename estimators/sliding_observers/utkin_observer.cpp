#include "estimators/sliding_observers/utkin_observer.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "numerics/slicot.hpp"
#include "core/errors.hpp"
#include "estimators/sliding_observers/output_coordinates.hpp"

namespace smcv::estimators {

using Eigen::MatrixXd;

std::vector<core::Hypothesis> check(const UtkinParams& p) {
  auto h = check_shapes(p.A, p.B, p.C, "(2.159)-(2.160)");
  if (!core::all_hold(h)) return h;
  h.push_back(observable(p.A, p.C));
  const long k = p.A.rows() - p.C.rows();
  bool stable = p.poles.size() == k && p.poles.allFinite();
  for (long i = 0; stable && i < k; ++i) stable = p.poles(i).real() < 0;
  h.push_back({"poles", "(2.161)", stable,
               fmt::format("{} poles given, must be n - p = {} finite values with real part < 0", p.poles.size(), k)});
  h.push_back(core::positive("rho", "(2.162)", p.rho, "rho"));
  return h;
}

UtkinObserver::UtkinObserver(const UtkinParams& p) : p_(p) {
  core::require_all(check(p));
  const long n = p.A.rows(), m = p.C.rows(), k = n - m;
  const auto oc = output_coordinates(p.C);
  T_ = oc.T;
  T_inv_ = oc.T_inv;
  const MatrixXd Ac = T_ * p.A * T_inv_;
  const MatrixXd A11 = Ac.topLeftCorner(k, k);
  A21_ = Ac.bottomLeftCorner(m, k);
  A22_ = Ac.bottomRightCorner(m, m);
  const auto placed = numerics::place_poles(A11.transpose(), A21_.transpose(), p.poles);
  if (!placed.status.ok)
    throw core::InvalidParameter(fmt::format("poles: {}: {} (2.161)", placed.status.routine, placed.status.what));
  L_ = placed.F.transpose();
  A_s_ = A11 + L_ * A21_;
  MatrixXd stacked(n, m);
  stacked << L_, -MatrixXd::Identity(m, m);
  G_ = T_inv_ * stacked;
  const auto lyap = numerics::solve_lyapunov(A_s_.transpose(), MatrixXd::Identity(k, k));
  if (!lyap.status.ok)
    throw core::InvalidParameter(fmt::format("poles: {}: {} (2.161)", lyap.status.routine, lyap.status.what));
  P_s_ = lyap.X;
  xh_ = Eigen::VectorXd::Zero(n);
  nu_ = Eigen::VectorXd::Zero(m);
  dx_ = Eigen::VectorXd::Zero(n);
}

double UtkinObserver::required_rho(double e1_0) const {
  const MatrixXd Pinv = P_s_.inverse();
  const double lmax = Eigen::SelfAdjointEigenSolver<MatrixXd>(P_s_).eigenvalues().maxCoeff();
  double worst = 0;
  for (long i = 0; i < A21_.rows(); ++i)
    worst = std::max(worst, std::sqrt((A21_.row(i) * Pinv * A21_.row(i).transpose())(0, 0)));
  return worst * std::sqrt(lmax) * e1_0;
}

const Eigen::VectorXd& UtkinObserver::step(const Eigen::VectorXd& u, const Eigen::VectorXd& y, double dt) {
  nu_.noalias() = p_.C * xh_;
  for (long i = 0; i < nu_.size(); ++i) {
    const double e = nu_(i) - y(i);
    nu_(i) = p_.rho * ((e > 0) - (e < 0));
  }
  dx_.noalias() = p_.A * xh_;
  dx_.noalias() += p_.B * u;
  dx_.noalias() += G_ * nu_;
  xh_ += dt * dx_;
  return xh_;
}

}  // namespace smcv::estimators
