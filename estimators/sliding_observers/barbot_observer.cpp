#include "estimators/sliding_observers/barbot_observer.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const BarbotParams& p) {
  std::vector<core::Hypothesis> h;
  h.push_back({"n", "(2.200)", p.n >= 2 && p.n <= kMaxTriangularOrder,
               fmt::format("n = {}, must be an integer in 2..{}", p.n, kMaxTriangularOrder)});
  for (int i = 0; i < std::min(std::max(p.n, 0), kMaxTriangularOrder); ++i) {
    const double v = p.lambda[static_cast<std::size_t>(i)];
    h.push_back({fmt::format("lambda[{}]", i + 1), "(2.202)", std::isfinite(v) && v > 0,
                 fmt::format("lambda_{} = {}, must be finite and > 0", i + 1, v)});
  }
  h.push_back(core::positive("filter_time", "(2.203)-(2.205)", p.filter_time, "filter_time, the equivalent-value filter's time constant"));
  return h;
}

BarbotObserver::BarbotObserver(const BarbotParams& p, TriangularRow row) : p_(p), row_(std::move(row)) {
  core::require_all(check(p));
  if (!row_) throw core::InvalidParameter("row: the triangular system's right-hand side is empty (2.200)");
}

void BarbotObserver::reset(const TriangularState& zeta_hat0) {
  zh_ = zeta_hat0;
  zt_ = {};
  eq_ = {};
}

const TriangularState& BarbotObserver::step(double y, double u, double dt) {
  const int n = p_.n;
  const double a = dt / p_.filter_time;
  zt_[0] = y;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double e = zt_[k] - zh_[k];
    const double sw = p_.lambda[k] * ((e > 0) - (e < 0));
    dz_[k] = sw;
    if (i + 1 < n) {
      eq_[k] = (eq_[k] + a * sw) / (1 + a);   // {lambda_i sgn(.)}_eq, implicit first-order filter
      zt_[k + 1] = zh_[k + 1] + eq_[k];       // (2.203)-(2.205)
    }
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    dz_[k] += row_(i, zt_, u) + (i + 1 < n ? zh_[k + 1] : 0.0);   // (2.202)
  }
  for (int i = 0; i < n; ++i) zh_[static_cast<std::size_t>(i)] += dt * dz_[static_cast<std::size_t>(i)];
  return zh_;
}

}  // namespace smcv::estimators
