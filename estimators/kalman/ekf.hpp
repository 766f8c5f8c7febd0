#pragma once
// The extended Kalman filter of Section 3.5 with H = I and the parametrized process noise
// Q = [[q11, q12], [q12, q22]] of (3.110)-(3.111); and the reformulated SVSF with the optimal
// deterministic gain K_opt = R (P_{k+1|k} + R)^-1 of Theorem 2 (3.46), which by Theorem 3 is the same
// filter written the SVSF way.
#include <vector>

#include "core/records.hpp"
#include "estimators/common/covariance.hpp"
#include "estimators/common/filter_model.hpp"

namespace smcv::estimators {

struct EkfParams {
  double q11 = 0, q12 = 0, q22 = 0;   // (3.111)
  core::Mat2 Q() const { return (core::Mat2() << q11, q12, q12, q22).finished(); }
};

// Q positive semidefinite (3.111), each entry finite.
std::vector<core::Hypothesis> check(const EkfParams& p);

// What both filters share: the estimate, P_{k+1|k} = F P F^T + Q, the output error covariance
// S = P_{k+1|k} + R (3.37) by its L D L^T factor, and the report of a non-positive-definite S or a
// non-finite prediction (after which the estimate falls back to the measurement).
class KalmanPrediction {
 public:
  KalmanPrediction(ModelPtr model, const core::Mat2& Q, const core::Mat2& R, const core::Mat2& P0);
  void reset(const core::Vec2& y0, const core::Mat2& P0);
  // The prediction step from x̂_k; false (estimate = y_next, reported in health) when it failed.
  bool predict(double u, const core::Vec2& y_next);
  // S^-1 B by the factor (never an explicit inverse).
  core::Mat2 solve(const core::Mat2& B) const { return ldlt_.solve(B); }
  const core::Vec2& x_pred() const { return x_pred_; }
  const core::Mat2& P_prior() const { return P_prior_; }
  const core::Mat2& R() const { return R_; }
  // The correction of the filter; P kept symmetric: (I - K) P- is symmetric only in exact
  // arithmetic, and the drift grows until the factorization of S fails.
  void correct(const core::Vec2& x, const core::Mat2& P) {
    x_ = x;
    P_ = 0.5 * (P + P.transpose());
  }
  const core::Vec2& estimate() const { return x_; }
  const core::Mat2& P() const { return P_; }
  const FilterHealth& health() const { return health_; }

 private:
  ModelPtr model_;
  core::Mat2 Q_, R_, P_, P_prior_ = core::Mat2::Zero();
  Ldlt2 ldlt_{core::Mat2::Zero()};
  core::Vec2 x_ = core::Vec2::Zero(), x_pred_ = core::Vec2::Zero();
  long k_ = 0;
  FilterHealth health_;
};

class Ekf {
 public:
  // Throws core::InvalidParameter for Q not PSD or R not PD.
  Ekf(ModelPtr model, const EkfParams& params, const core::Mat2& R, const core::Mat2& P0)
      : pred_(std::move(model), params.Q(), R, P0) {}
  void reset(const core::Vec2& y0, const core::Mat2& P0) { pred_.reset(y0, P0); }
  const core::Vec2& step(double u, const core::Vec2& y_next);
  const core::Vec2& estimate() const { return pred_.estimate(); }
  const core::Mat2& P() const { return pred_.P(); }
  const FilterHealth& health() const { return pred_.health(); }

 private:
  KalmanPrediction pred_;
};

// (3.19)-(3.21) with Lambda~ replaced by K_opt (3.46); P_{k+1} = R - R S^-1 R (3.45 at K_opt).
class OptimalGainSvsf {
 public:
  OptimalGainSvsf(ModelPtr model, const EkfParams& params, const core::Mat2& R, const core::Mat2& P0)
      : pred_(std::move(model), params.Q(), R, P0) {}
  void reset(const core::Vec2& y0, const core::Mat2& P0) { pred_.reset(y0, P0); }
  const core::Vec2& step(double u, const core::Vec2& y_next);
  const core::Vec2& estimate() const { return pred_.estimate(); }
  const core::Mat2& P() const { return pred_.P(); }
  const core::Mat2& gain() const { return K_; }
  const core::Mat2& prior() const { return pred_.P_prior(); }   // P_{k+1|k} of the last step
  const FilterHealth& health() const { return pred_.health(); }

 private:
  KalmanPrediction pred_;
  core::Mat2 K_ = core::Mat2::Zero();
};

}  // namespace smcv::estimators
