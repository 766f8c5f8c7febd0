#include "plants/narx_model.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::plants {

std::string describe(const NarxShape& s) {
  return fmt::format("p = [y_k .. y_k-{}; u_k .. u_k-{}; 1], {} entries (r = {}, m = {}, ny = {}, nu = {})", s.ny - 1,
                     s.nu - 1, s.n(), s.r, s.m, s.ny, s.nu);
}

std::vector<core::Hypothesis> check(const NarxShape& s) {
  const long long weights = static_cast<long long>(s.r) * (static_cast<long long>(s.r) * s.ny +
                                                           static_cast<long long>(s.m) * s.nu + 1);
  return {{"r >= 1", "(4.1)", s.r >= 1, fmt::format("r = {} outputs", s.r)},
          {"m >= 1", "(4.1)", s.m >= 1, fmt::format("m = {} inputs", s.m)},
          {"ny >= 1", "(4.1)", s.ny >= 1, fmt::format("ny = {} delayed outputs", s.ny)},
          {"nu >= 2", "(4.1)", s.nu >= 2, fmt::format("nu = {} delayed inputs", s.nu)},
          {"r n <= 10000 weights", "(4.8)", s.r >= 1 && s.m >= 1 && s.ny >= 1 && s.nu >= 2 && weights <= 10000,
           fmt::format("r n = {} weights", weights)}};
}

NarxRegressor::NarxRegressor(const NarxShape& shape) : shape_(shape) {
  core::require_all(check(shape));
  ybar_ = Eigen::VectorXd::Zero(shape.r * shape.ny);
  ubar_ = Eigen::VectorXd::Zero(shape.m * (shape.nu - 1));
}

void NarxRegressor::reset(const Eigen::VectorXd& y0, const Eigen::VectorXd& u_prev) {
  for (int i = 0; i < shape_.ny; ++i) ybar_.segment(i * shape_.r, shape_.r) = y0;
  for (int i = 0; i + 1 < shape_.nu; ++i) ubar_.segment(i * shape_.m, shape_.m) = u_prev;
}

void NarxRegressor::regressor(const Eigen::VectorXd& u_k, Eigen::VectorXd& p) const {
  const int ny = static_cast<int>(ybar_.size()), m = shape_.m, nb = static_cast<int>(ubar_.size());
  p.head(ny) = ybar_;
  p.segment(ny, m) = u_k;
  p.segment(ny + m, nb) = ubar_;
  p(p.size() - 1) = 1.0;
}

void NarxRegressor::advance(const Eigen::VectorXd& y_next, const Eigen::VectorXd& u_k) {
  const int r = shape_.r, m = shape_.m;
  for (int i = shape_.ny - 1; i > 0; --i) ybar_.segment(i * r, r) = ybar_.segment((i - 1) * r, r);
  ybar_.head(r) = y_next;
  for (int i = shape_.nu - 2; i > 0; --i) ubar_.segment(i * m, m) = ubar_.segment((i - 1) * m, m);
  if (ubar_.size() > 0) ubar_.head(m) = u_k;
}

NarxStateSpace narx_state_space(const NarxShape& s, const Eigen::MatrixXd& Z) {
  const int r = s.r, m = s.m, nx = s.state();
  if (Z.rows() != r || Z.cols() != s.n())
    throw core::InvalidParameter(fmt::format("narx_state_space: Z is {}x{}, the shape needs {}x{} (4.5)", Z.rows(),
                                             Z.cols(), r, s.n()));
  NarxStateSpace out{Eigen::MatrixXd(nx, nx), Eigen::MatrixXd(nx, m), Eigen::MatrixXd(r, nx)};
  fill_narx_state_space(s, Z, out);
  return out;
}

void fill_narx_state_space(const NarxShape& s, const Eigen::Ref<const Eigen::MatrixXd>& Z, NarxStateSpace& out) {
  const int r = s.r, m = s.m, ny = r * s.ny, nb = m * (s.nu - 1);
  out.A.setZero();
  out.B.setZero();
  out.C.setZero();
  // y_{k+1} = A_k ybar_k + N_k u_k + B_k ubar_{k-1} + b_k (4.18): the first r rows.
  out.A.block(0, 0, r, ny) = Z.leftCols(ny);
  out.A.block(0, ny, r, nb) = Z.middleCols(ny + m, nb);
  out.A.block(0, ny + nb, r, r).setIdentity();
  out.B.topRows(r) = Z.middleCols(ny, m);
  // The older outputs shift down (T), the inputs shift (S) with u_k entering on top, b stays.
  if (ny > r) out.A.block(r, 0, ny - r, ny - r).setIdentity();
  if (nb > 0) out.B.block(ny, 0, m, m).setIdentity();
  if (nb > m) out.A.block(ny + m, ny, nb - m, nb - m).setIdentity();
  out.A.block(ny + nb, ny + nb, r, r).setIdentity();
  out.C.leftCols(r).setIdentity();   // (4.21)
}

void fill_narx_state(const NarxRegressor& h, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) {
  const auto ny = h.outputs().size(), nb = h.past_inputs().size();
  x.head(ny) = h.outputs();
  x.segment(ny, nb) = h.past_inputs();
  x.tail(b.size()) = b;
}

Eigen::VectorXd narx_state(const NarxRegressor& h, const Eigen::VectorXd& b) {
  Eigen::VectorXd x(h.shape().state());
  fill_narx_state(h, b, x);
  return x;
}

}  // namespace smcv::plants
