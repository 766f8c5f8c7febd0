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
    : shape_(shape), params_(params), llt_(std::max(shape.r, 1)) {   // sized in place: a copied LLT
                                                                    // reads its unset info flag (UBSan)
  core::require_all(check(shape));
  core::require_all(check(params));
  const int N = shape.weights(), r = shape.r;
  zeta_ = Eigen::VectorXd::Constant(N, params.zeta0);
  e_.resize(r);
  dzeta_.resize(N);
  P_ = params.p0 * Eigen::MatrixXd::Identity(N, N);
  A_.resize(N, N);
  HP_.resize(r, N);
  Kt_.resize(r, N);
  AHt_.resize(N, r);
  S_.resize(r, r);
}

void NarxIdentifier::predict(const Eigen::VectorXd& p, Eigen::VectorXd& y) const {
  y.noalias() = Z() * p;
}

void NarxIdentifier::update(const Eigen::VectorXd& p, const Eigen::VectorXd& y_next) {
  ++k_;
  const int r = shape_.r, n = shape_.n();
  if (!p.allFinite() || !y_next.allFinite()) {
    health_.fail(k_, "non-finite data {y_{k+1}, p_k} (4.16): update skipped");
    return;
  }
  // (4.11): P_{k+1|k} = P_k + alpha I, in place (restored if the update is skipped).
  P_.diagonal().array() += params_.alpha;
  // H P = sum_j p_j P(rows of block j)   (4.15)
  HP_.setZero();
  for (int j = 0; j < n; ++j) HP_.noalias() += p(j) * P_.middleRows(j * r, r);
  // S = H P H^T + R
  S_.setZero();
  for (int j = 0; j < n; ++j) S_.noalias() += p(j) * HP_.middleCols(j * r, r);
  S_.diagonal().array() += params_.beta;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success || !S_.allFinite()) {
    P_.diagonal().array() -= params_.alpha;
    health_.fail(k_, "innovation covariance H P H^T + R not positive definite (4.13): update skipped");
    return;
  }
  // K^T = S^-1 H P (P symmetric), (4.13); innovation e = y - Z p (4.12).
  Kt_ = HP_;
  llt_.solveInPlace(Kt_);
  e_ = y_next;
  e_.noalias() -= Z() * p;
  dzeta_.noalias() = Kt_.transpose() * e_;
  // Joseph form (4.14): A = (I - K H) P = P - K (H P); P = A (I - K H)^T + K R K^T.
  A_ = P_;
  A_.noalias() -= Kt_.transpose() * HP_;
  AHt_.setZero();
  for (int j = 0; j < n; ++j) AHt_.noalias() += p(j) * A_.middleCols(j * r, r);
  P_ = A_;
  P_.noalias() -= AHt_ * Kt_;
  P_.noalias() += params_.beta * (Kt_.transpose() * Kt_);
  A_ = P_.transpose();   // symmetric up to rounding: keep it exactly so
  P_ += A_;
  P_ *= 0.5;
  if (!dzeta_.allFinite() || !P_.allFinite() || (P_.diagonal().array() <= 0).any()) {
    // Undo: A = P_old - K H P_old cannot be inverted cheaply, so the covariance restarts from P_0.
    P_ = params_.p0 * Eigen::MatrixXd::Identity(P_.rows(), P_.cols());
    health_.fail(k_, "covariance lost positive definiteness or became non-finite (4.14): P reset to P_0");
    return;
  }
  zeta_ += dzeta_;
  weight_change_ = dzeta_.norm();   // ||Delta Z_k||_F (4.54)
}

}  // namespace smcv::estimators
