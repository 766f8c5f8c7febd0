#include "estimators/kalman/ekf.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "estimators/common/covariance.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const EkfParams& p) {
  return check_positive_semidefinite(p.Q(), "ekf.Q", "(3.111)");
}

KalmanPrediction::KalmanPrediction(ModelPtr model, const core::Mat2& Q, const core::Mat2& R,
                                   const core::Mat2& P0)
    : model_(require_model(std::move(model))), Q_(Q), R_(R), P_(P0) {
  auto h = check_positive_semidefinite(Q, "ekf.Q", "(3.111)");
  for (auto& x : check_positive_definite(R, "R", "(3.30), (3.104)")) h.push_back(x);
  for (auto& x : check_positive_semidefinite(P0, "P0", "(3.107)")) h.push_back(x);
  core::require_all(h);
}

void KalmanPrediction::reset(const core::Vec2& y0, const core::Mat2& P0) {
  x_ = y0;
  P_ = P0;
  k_ = 0;
  health_ = {};
}

bool KalmanPrediction::predict(double u, const core::Vec2& y_next) {
  ++k_;
  if (health_.ok) {
    const core::Mat2 F = model_->jacobian(x_, u);
    x_pred_ = model_->predict(x_, u);                                      // (3.19)
    const core::Mat2 prior = F * P_ * F.transpose() + Q_;
    ldlt_ = Ldlt2(prior + R_);                                            // S (3.37)
    if (x_pred_.allFinite() && ldlt_.ok) {
      P_prior_ = prior;
      return true;
    }
    health_.fail(k_, "P_{k+1|k} + R not positive definite, or the prediction is not finite");
  }
  x_ = y_next;   // reported, not propagated: the measurement from here on
  return false;
}

const core::Vec2& Ekf::step(double u, const core::Vec2& y_next) {
  if (!pred_.predict(u, y_next)) return pred_.estimate();
  const core::Mat2 K = pred_.solve(pred_.P_prior()).transpose();         // P- (P- + R)^-1 (3.51), S symmetric
  pred_.correct(pred_.x_pred() + K * (y_next - pred_.x_pred()), (core::Mat2::Identity() - K) * pred_.P_prior());
  return pred_.estimate();
}

const core::Vec2& OptimalGainSvsf::step(double u, const core::Vec2& y_next) {
  if (!pred_.predict(u, y_next)) return pred_.estimate();
  K_ = pred_.solve(pred_.R()).transpose();                                // R S^-1 (3.46), S and R symmetric
  pred_.correct(y_next - K_ * (y_next - pred_.x_pred()),                  // (3.20)-(3.21)
                pred_.R() - K_ * pred_.R());                              // R - R S^-1 R, (3.45) at K_opt
  return pred_.estimate();
}

}  // namespace smcv::estimators
