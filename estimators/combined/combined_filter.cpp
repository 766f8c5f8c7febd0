#include "estimators/combined/combined_filter.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "estimators/common/covariance.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const CombinedParams& p) {
  std::vector<core::Hypothesis> h;
  auto add = [&](std::string id, const char* eq, bool holds, std::string detail) {
    h.push_back({std::move(id), eq, holds, std::move(detail)});
  };
  add("ca.alpha_bar > 0, ca.beta_bar > 0, alpha_bar + beta_bar < 1", "(3.64)",
      p.alpha_bar > 0 && p.beta_bar > 0 && p.alpha_bar + p.beta_bar < 1,
      fmt::format("ca.alpha_bar = {}, ca.beta_bar = {}: need both > 0 and alpha_bar + beta_bar = {} < 1",
                  p.alpha_bar, p.beta_bar, p.alpha_bar + p.beta_bar));
  add("ca.iota_bar in [0, 1]", "(3.75)", p.iota_bar >= 0 && p.iota_bar <= 1,
      fmt::format("ca.iota_bar = {}, must lie in [0, 1]", p.iota_bar));
  add("ca.eta in (0, 1]", "(3.66)", p.eta > 0 && p.eta <= 1, fmt::format("ca.eta = {}, must lie in (0, 1]", p.eta));
  add("ca.zeta in [0, 1]", "(3.57)", p.zeta >= 0 && p.zeta <= 1,
      fmt::format("ca.zeta = {}, must lie in [0, 1]", p.zeta));
  for (int i = 0; i < 2; ++i)
    add(fmt::format("ca.psi{} > 0", i + 1), "(3.17), (3.84)", p.psi[i] > 0 && std::isfinite(p.psi[i]),
        fmt::format("ca.psi{} = {}, must be > 0 and finite", i + 1, p.psi[i]));
  add("ca.N >= 1", "(3.53)", p.N >= 1, fmt::format("ca.N = {}, must be an integer >= 1", p.N));
  return h;
}

CombinedFilter::CombinedFilter(ModelPtr model, const CombinedParams& params, const core::Mat2& R,
                               const core::Mat2& P0)
    : model_(require_model(std::move(model))), p_(params), R_(R), P_dagger_(P0) {
  auto h = check(params);
  for (auto& x : check_positive_definite(R, "R", "(3.30), (3.104)")) h.push_back(x);
  for (auto& x : check_positive_semidefinite(P0, "P0", "(3.107)")) h.push_back(x);
  core::require_all(h);
  window_.assign(static_cast<std::size_t>(params.N), core::Vec2::Zero());
}

void CombinedFilter::reset(const core::Vec2& y0, const core::Mat2& P0) {
  x_ = y0;
  P_dagger_ = P0;
  sum_.setZero();
  head_ = count_ = 0;
  k_ = exceedings_ = 0;
  health_ = {};
}

const core::Vec2& CombinedFilter::step(double u, const core::Vec2& y_next) {
  ++k_;
  const core::Vec2 x_pred = model_->predict(x_, u);                         // (3.79)
  if (!health_.ok || !x_pred.allFinite()) {
    // Reported, not propagated: the filter falls back to the measurement from here on.
    health_.fail(k_, "prediction not finite");
    x_ = y_next;
    return x_;
  }
  const core::Vec2 e = y_next - x_pred;                                    // (3.80)
  // (3.53) as a running sum over the last N outer products; before N samples exist, their mean.
  if (count_ == window_.size()) {
    const core::Vec2& old = window_[head_];
    sum_ -= old * old.transpose();
  } else {
    ++count_;
  }
  window_[head_] = e;
  head_ = (head_ + 1) % window_.size();
  sum_ += e * e.transpose();
  S_hat_ = sum_ / static_cast<double>(count_);
  const core::Mat2 p_star = p_.alpha_bar * (S_hat_ - R_) + p_.beta_bar * p_.zeta * R_ +
                            (1 - p_.alpha_bar - p_.beta_bar) * P_dagger_;  // (3.85)
  P_dagger_ = psd_repair(p_star, R_, p_.eta);                              // (3.65)-(3.67)
  const core::Mat2 M = P_dagger_ + R_;
  const Ldlt2 ldlt(M);
  if (!ldlt.ok) {
    health_.fail(k_, "P†_{k+1|k} + R not positive definite");
    x_ = y_next;
    return x_;
  }
  const core::Vec2 svsf_gain(1 - std::abs(e(0)) / p_.psi[0], 1 - std::abs(e(1)) / p_.psi[1]);   // (3.70)
  Xi_ = p_.iota_bar * ldlt.solve(R_).transpose();                          // R (P† + R)^-1 (3.68), (3.74)
  Xi_.diagonal() += (1 - p_.iota_bar) * svsf_gain;
  const core::Vec2 theta((std::abs(e(0)) <= p_.psi[0]) ? 1.0 : 0.0,
                         (std::abs(e(1)) <= p_.psi[1]) ? 1.0 : 0.0);       // (3.77), (3.83)
  exceedings_ += (theta(0) == 0) + (theta(1) == 0);
  x_ = y_next - theta.asDiagonal() * (Xi_ * e);                            // (3.81)
  return x_;
}

}  // namespace smcv::estimators
