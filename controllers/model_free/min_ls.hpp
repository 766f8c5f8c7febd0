#pragma once
// The min-norm least-squares controller of Section 4.1.2, (4.22)-(4.28): with control variables
// z = L y (4.22) and the identified one-step prediction (4.18), u_k solves L N_k u_k = c_k with
//   c_k = z_ref,k+1 - L (A_k ybar_k + B_k ubar_k-1 + b_k)                            (4.24)
// in the least-squares sense with minimal norm: u = V1 Sigma1^-1 U1^T c (4.26)-(4.28), from an SVD of
// L N_k whose rank p counts the singular values above rank_tolerance times the largest (stated in
// the scenario; an all-zero L N_k has rank 0 and gives u = 0). The input limits are the plant's
// (4.50): the loop clamps the returned input.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "core/records.hpp"
#include "plants/narx_model.hpp"

namespace smcv::controllers {

struct MinLsParams {
  Eigen::MatrixXd L;            // l x r, (4.22)
  double rank_tolerance = 0;    // relative: sigma_i > rank_tolerance sigma_1 counts, in (0, 1)
};

// L is l x r with 1 <= l, finite; 0 < rank_tolerance < 1.
std::vector<core::Hypothesis> check(const MinLsParams& p, const plants::NarxShape& shape);

class MinLsController {
 public:
  MinLsController(const plants::NarxShape& shape, const MinLsParams& params);   // throws InvalidParameter

  // u_k for the reference z_ref,k+1, the identified weights Z (r x n, (4.5)) and the history; no
  // allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::MatrixXd>& Z, const plants::NarxRegressor& history,
                              const Eigen::VectorXd& z_ref_next);
  int rank() const { return rank_; }

 private:
  plants::NarxShape shape_;
  MinLsParams params_;
  Eigen::VectorXd p0_, free_, c_, u_, zero_u_, w_;
  Eigen::MatrixXd LN_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  int rank_ = 0;
};

}  // namespace smcv::controllers
