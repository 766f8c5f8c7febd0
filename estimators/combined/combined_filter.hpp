#pragma once
// The combined SVSF / Kalman filter (CA) of Section 3.3, summarized in (3.79)-(3.85): the output
// error covariance estimated over a window of N samples (3.53), the WLS covariance estimate (3.63),
// its positive-semidefinite repair (3.65)-(3.67), the combined gain (3.74) and the switching
// Theta (3.77) in the correction (3.81).
#include <array>
#include <vector>

#include "core/records.hpp"
#include "estimators/common/filter_model.hpp"

namespace smcv::estimators {

struct CombinedParams {
  double alpha_bar = 0.2;             // weight of S^ - R, (3.63)
  double beta_bar = 0.01;             // weight of zeta R, (3.63); 0 < a, b, a + b < 1 (3.64)
  double iota_bar = 1;                // weight of the Kalman gain, 0 <= i <= 1 (3.75)
  double eta = 0.5;                   // repair scale, (0, 1] (3.66)
  double zeta = 0.5;                  // P ~ zeta R, [0, 1] (3.57)
  std::array<double, 2> psi{1, 1};    // boundary layer widths, > 0 (3.17)
  int N = 10;                         // window of (3.53), >= 1
};

std::vector<core::Hypothesis> check(const CombinedParams& p);

class CombinedFilter {
 public:
  // The window's storage is allocated here, never in step(). Throws core::InvalidParameter.
  CombinedFilter(ModelPtr model, const CombinedParams& params, const core::Mat2& R,
                 const core::Mat2& P0);
  void reset(const core::Vec2& y0, const core::Mat2& P0);
  const core::Vec2& step(double u, const core::Vec2& y_next);   // O(1) in N
  const core::Vec2& estimate() const { return x_; }
  const core::Mat2& covariance() const { return P_dagger_; }    // P†_{k+1|k}
  const core::Mat2& gain() const { return Xi_; }                // Xi*_{k+1} (3.74)
  const core::Mat2& window_mean() const { return S_hat_; }      // S^_{k+1} (3.53)
  long exceedings() const { return exceedings_; }               // zeros of Theta so far (Table 3.3)
  long steps() const { return k_; }
  const FilterHealth& health() const { return health_; }

 private:
  ModelPtr model_;
  CombinedParams p_;
  core::Mat2 R_, P_dagger_, S_hat_ = core::Mat2::Zero(), Xi_ = core::Mat2::Zero();
  core::Vec2 x_ = core::Vec2::Zero();
  std::vector<core::Vec2> window_;    // the last N output errors (ring)
  core::Mat2 sum_ = core::Mat2::Zero();
  std::size_t head_ = 0, count_ = 0;
  long k_ = 0, exceedings_ = 0;
  FilterHealth health_;
};

}  // namespace smcv::estimators
