#include "controllers/model_free/min_ls.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const MinLsParams& p, const plants::NarxShape& shape) {
  return {{"L is l x r, l >= 1", "(4.22)", p.L.rows() >= 1 && p.L.cols() == shape.r,
           fmt::format("L is {}x{}, the model has r = {} outputs", p.L.rows(), p.L.cols(), shape.r)},
          {"L finite", "(4.22)", p.L.allFinite(), "L has a non-finite entry"},
          {"0 < rank_tolerance < 1", "(4.26)-(4.27)",
           std::isfinite(p.rank_tolerance) && p.rank_tolerance > 0 && p.rank_tolerance < 1,
           fmt::format("rank_tolerance = {}, relative to the largest singular value", p.rank_tolerance)}};
}

MinLsController::MinLsController(const plants::NarxShape& shape, const MinLsParams& params)
    : shape_(shape),
      params_(params),
      svd_(std::max<Eigen::Index>(params.L.rows(), 1), std::max(shape.m, 1), Eigen::ComputeThinU | Eigen::ComputeThinV) {
  core::require_all(plants::check(shape));
  core::require_all(check(params, shape));
  const int l = static_cast<int>(params.L.rows()), m = shape.m;
  p0_.resize(shape.n());
  free_.resize(shape.r);
  c_.resize(l);
  u_ = Eigen::VectorXd::Zero(m);
  zero_u_ = Eigen::VectorXd::Zero(m);
  w_.resize(std::min(l, m));
  LN_.resize(l, m);
}

const Eigen::VectorXd& MinLsController::step(const Eigen::Ref<const Eigen::MatrixXd>& Z,
                                             const plants::NarxRegressor& history,
                                             const Eigen::VectorXd& z_ref_next) {
  // A ybar + B ubar + b: the prediction (4.18) with u_k = 0.
  history.regressor(zero_u_, p0_);
  free_.noalias() = Z * p0_;
  c_ = z_ref_next;
  c_.noalias() -= params_.L * free_;                                        // (4.24)
  LN_.noalias() = params_.L * Z.middleCols(shape_.r * shape_.ny, shape_.m);
  svd_.compute(LN_);                                                        // (4.26)
  const auto& s = svd_.singularValues();
  const double cut = params_.rank_tolerance * (s.size() > 0 ? s(0) : 0.0);
  rank_ = 0;
  while (rank_ < s.size() && s(rank_) > cut && s(rank_) > 0) ++rank_;
  // u = V1 Sigma1^-1 U1^T c (4.28)
  w_.head(rank_).noalias() = svd_.matrixU().leftCols(rank_).transpose() * c_;
  w_.head(rank_).array() /= s.head(rank_).array();
  u_.noalias() = svd_.matrixV().leftCols(rank_) * w_.head(rank_);
  if (!u_.allFinite()) u_.setZero();
  return u_;
}

}  // namespace smcv::controllers
