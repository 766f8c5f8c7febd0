#pragma once
// Recursive identification of the local linear model (4.5) by the Kalman filter (4.9)-(4.17):
//   zeta_{k+1|k} = zeta_k, P_{k+1|k} = P_k + Q                                   (4.10)-(4.11)
//   K = P H^T (H P H^T + R)^-1, zeta_{k+1} = zeta_{k+1|k} + K (y_{k+1} - H zeta)  (4.12)-(4.13)
//   P_{k+1} = K R K^T + (I - K H) P_{k+1|k} (I - K H)^T   (Joseph form)           (4.14)
//   H = p_k^T kron I_r                                                             (4.15)
// with Q = alpha I, R = beta I, P_0 = p0 I and zeta_0 = zeta0 1 (Section 4.1.3: 1e10 and 1).
// Structure: with H = p^T kron I_r and priors that are multiples of the identity (the only ones
// NarxKalmanParams admits), P_k = Pi_k kron I_r exactly for an n x n Pi_k, H P H^T + R = s I_r with the
// scalar s = p^T Pi p + beta, K = (g kron I_r) with g = Pi p / s, so that
//   Z_{k+1} = Z + e g^T  (a rank-one update, e = y - Z p),   Pi_{k+1} = (I - g p^T) Pi (I - g p^T)^T + beta g g^T
// (the Joseph form (4.14) on Pi): an n x n recursion instead of an r n x r n one. The test suite's
// reference is the general r n x r n recursion with H formed. ||Delta Z_k||_F (4.54) is ||e|| ||g||. An
// update whose innovation variance is not positive or whose result is not finite is skipped and
// reported in health(); the estimate never becomes NaN.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"
#include "estimators/common/filter_model.hpp"
#include "plants/narx_model.hpp"

namespace smcv::estimators {

// No default is a thesis value: a default set fails check().
struct NarxKalmanParams {
  double alpha = -1;   // Q = alpha I, 0 <= alpha (4.17)
  double beta = 0;     // R = beta I, 0 < beta (4.17)
  double p0 = 0;       // P_0 = p0 I, > 0
  double zeta0 = 0;    // zeta_0 = zeta0 1, finite
};

// 0 <= alpha, 0 < beta, 0 < p0, all finite (4.17).
std::vector<core::Hypothesis> check(const NarxKalmanParams& p);

class NarxIdentifier {
 public:
  // Throws core::InvalidParameter naming the rule (check() of shape and params).
  NarxIdentifier(const plants::NarxShape& shape, const NarxKalmanParams& params);

  // One update with the data {y_{k+1}, p_k} of (4.16); no allocation, no exceptions.
  void update(const Eigen::VectorXd& p, const Eigen::VectorXd& y_next);
  // y = Z p (4.18) into `y` (size r); no allocation.
  void predict(const Eigen::VectorXd& p, Eigen::VectorXd& y) const;

  const Eigen::VectorXd& weights() const { return zeta_; }          // zeta = vec(Z), column-major
  Eigen::Map<const Eigen::MatrixXd> Z() const { return {zeta_.data(), shape_.r, shape_.n()}; }
  // P = Pi kron I_r (4.14), formed on request; Pi itself (n x n).
  Eigen::MatrixXd covariance() const;
  const Eigen::MatrixXd& regressor_covariance() const { return Pi_; }
  double weight_change() const { return weight_change_; }           // ||Delta Z_k||_F of the last update (4.54)
  const FilterHealth& health() const { return health_; }
  long updates() const { return k_; }
  const plants::NarxShape& shape() const { return shape_; }

 private:
  plants::NarxShape shape_;
  NarxKalmanParams params_;
  Eigen::VectorXd zeta_, e_, Pip_, g_, Ap_;
  Eigen::MatrixXd Pi_, A_;
  double weight_change_ = 0;
  long k_ = 0;
  FilterHealth health_;
};

}  // namespace smcv::estimators
