#include "estimators/ekf.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "estimators/covariance.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const EkfParams& p) {
  return check_positive_semidefinite(p.Q(), "ekf.Q", "(3.111)");
}

CovariancePropagation::CovariancePropagation(const core::Mat2& Q, const core::Mat2& R, const core::Mat2& P0)
    : Q_(Q), R_(R), P_(P0) {
  auto h = check_positive_semidefinite(Q, "ekf.Q", "(3.111)");
  for (auto& x : check_positive_definite(R, "R", "(3.30), (3.104)")) h.push_back(x);
  for (auto& x : check_positive_semidefinite(P0, "P0", "(3.107)")) h.push_back(x);
  core::require_all(h);
}

bool CovariancePropagation::predict(const core::Mat2& F) {
  const core::Mat2 prior = F * P_ * F.transpose() + Q_;
  const core::Mat2 S = prior + R_;                                        // (3.37)
  ldlt_ = Ldlt2(S);
  if (!ldlt_.ok) return false;
  P_prior_ = prior;
  return true;
}

Ekf::Ekf(const FilterModel& model, const EkfParams& params, const core::Mat2& R, const core::Mat2& P0)
    : model_(model), cov_(params.Q(), R, P0) {}

void Ekf::reset(const core::Vec2& y0, const core::Mat2& P0) {
  x_ = y0;
  cov_.reset(P0);
  k_ = 0;
  health_ = {};
}

const core::Vec2& Ekf::step(double u, const core::Vec2& y_next) {
  ++k_;
  const core::Mat2 F = model_.jacobian(x_, u);
  const core::Vec2 x_pred = model_.predict(x_, u);
  if (!health_.ok || !x_pred.allFinite() || !cov_.predict(F)) {
    // Reported, not propagated: the filter falls back to the measurement from here on.
    health_.fail(k_, "innovation covariance P_{k+1|k} + R not positive definite (or prediction not finite)");
    x_ = y_next;
    return x_;
  }
  const core::Mat2 K = cov_.solve(cov_.P_prior()).transpose();           // P- (P- + R)^-1 (3.51), S symmetric
  x_ = x_pred + K * (y_next - x_pred);
  cov_.set_posterior((core::Mat2::Identity() - K) * cov_.P_prior());
  return x_;
}

OptimalGainSvsf::OptimalGainSvsf(const FilterModel& model, const EkfParams& params, const core::Mat2& R,
                                 const core::Mat2& P0)
    : model_(model), cov_(params.Q(), R, P0) {}

void OptimalGainSvsf::reset(const core::Vec2& y0, const core::Mat2& P0) {
  x_ = y0;
  cov_.reset(P0);
  k_ = 0;
  health_ = {};
}

const core::Vec2& OptimalGainSvsf::step(double u, const core::Vec2& y_next) {
  ++k_;
  const core::Mat2 F = model_.jacobian(x_, u);
  const core::Vec2 x_pred = model_.predict(x_, u);                        // (3.19)
  if (!health_.ok || !x_pred.allFinite() || !cov_.predict(F)) {
    health_.fail(k_, "output error covariance P_{k+1|k} + R not positive definite (or prediction not finite)");
    x_ = y_next;
    return x_;
  }
  K_ = cov_.solve(cov_.R()).transpose();                                  // R S^-1 (3.46), S and R symmetric
  x_ = y_next - K_ * (y_next - x_pred);                                   // (3.20)-(3.21)
  cov_.set_posterior(cov_.R() - K_ * cov_.R());                           // R - R S^-1 R, (3.45) at K_opt
  return x_;
}

}  // namespace smcv::estimators
