#include "estimators/narx/narx_identifier.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const NarxKalmanParams& p) {
  return {{"alpha >= 0", "(4.17)", std::isfinite(p.alpha) && p.alpha >= 0,
           fmt::format("alpha = {}, Q = alpha I must be finite and >= 0", p.alpha)},
          {"beta > 0", "(4.17)", std::isfinite(p.beta) && p.beta > 0,
           fmt::format("beta = {}, R = beta I must be finite and positive definite", p.beta)},
          {"p0 > 0", "(4.14)", std::isfinite(p.p0) && p.p0 > 0,
           fmt::format("p0 = {}, P_0 = p0 I must be finite and positive definite", p.p0)},
          {"zeta0 finite", "(4.10)", std::isfinite(p.zeta0), fmt::format("zeta0 = {}", p.zeta0)}};
}

NarxIdentifier::NarxIdentifier(const plants::NarxShape& shape, const NarxKalmanParams& params)
    : shape_(shape), params_(params) {
  core::require_all(check(shape));
  core::require_all(check(params));
  const int n = shape.n(), r = shape.r;
  zeta_ = Eigen::VectorXd::Constant(shape.weights(), params.zeta0);
  e_.resize(r);
  Pip_.resize(n);
  g_.resize(n);
  Ap_.resize(n);
  Pi_ = params.p0 * Eigen::MatrixXd::Identity(n, n);
  A_.resize(n, n);
}

Eigen::MatrixXd NarxIdentifier::covariance() const {
  const int n = shape_.n(), r = shape_.r;
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n * r, n * r);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) P.block(i * r, j * r, r, r).diagonal().setConstant(Pi_(i, j));
  return P;
}

void NarxIdentifier::predict(const Eigen::VectorXd& p, Eigen::VectorXd& y) const {
  y.noalias() = Z() * p;
}

void NarxIdentifier::update(const Eigen::VectorXd& p, const Eigen::VectorXd& y_next) {
  ++k_;
  if (!p.allFinite() || !y_next.allFinite()) {
    health_.fail(k_, "non-finite data {y_{k+1}, p_k} (4.16): update skipped");
    return;
  }
  // (4.11): Pi_{k+1|k} = Pi_k + alpha I, in place (restored if the update is skipped).
  Pi_.diagonal().array() += params_.alpha;
  // H P H^T + R = (p^T Pi p + beta) I_r (4.13), (4.15).
  Pip_.noalias() = Pi_ * p;
  const double s = p.dot(Pip_) + params_.beta;
  if (!(s > 0) || !std::isfinite(s)) {
    Pi_.diagonal().array() -= params_.alpha;
    health_.fail(k_, "innovation covariance H P H^T + R not positive definite (4.13): update skipped");
    return;
  }
  // K = g kron I_r, g = Pi p / s (4.13); innovation e = y - Z p (4.12).
  g_ = Pip_ / s;
  e_ = y_next;
  e_.noalias() -= Z() * p;
  // Joseph form (4.14) on Pi: A = (I - g p^T) Pi = Pi - g (Pi p)^T; Pi = A (I - g p^T)^T + beta g g^T.
  A_ = Pi_;
  A_.noalias() -= g_ * Pip_.transpose();
  Ap_.noalias() = A_ * p;
  Pi_ = A_;
  Pi_.noalias() -= Ap_ * g_.transpose();
  Pi_.noalias() += params_.beta * (g_ * g_.transpose());
  A_ = Pi_.transpose();   // symmetric up to rounding: keep it exactly so
  Pi_ += A_;
  Pi_ *= 0.5;
  const double change = e_.norm() * g_.norm();
  if (!std::isfinite(change) || !Pi_.allFinite() || (Pi_.diagonal().array() <= 0).any()) {
    // Undo: A = Pi_old - g (Pi_old p)^T cannot be inverted cheaply, so the covariance restarts from P_0.
    Pi_ = params_.p0 * Eigen::MatrixXd::Identity(Pi_.rows(), Pi_.cols());
    health_.fail(k_, "covariance lost positive definiteness or became non-finite (4.14): P reset to P_0");
    return;
  }
  // Z_{k+1} = Z + e g^T: zeta = vec(Z), column-major (4.13).
  Eigen::Map<Eigen::MatrixXd>(zeta_.data(), shape_.r, shape_.n()).noalias() += e_ * g_.transpose();
  weight_change_ = change;   // ||Delta Z_k||_F = ||e g^T||_F (4.54)
}

}  // namespace smcv::estimators
