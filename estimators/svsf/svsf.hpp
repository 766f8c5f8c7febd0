#pragma once
// The smooth variable structure filter (3.12)-(3.18) of Habibi (2007), and its reformulation of
// Theorem 1 (3.19)-(3.22), which is the SVSF with Phi = 0.
#include <algorithm>
#include <array>
#include <vector>

#include "core/records.hpp"
#include "estimators/common/filter_model.hpp"

namespace smcv::estimators {

struct SvsfParams {
  std::array<double, 2> phi{0, 0};   // convergence rates, 0 <= phi_i < 1 (3.9)
  std::array<double, 2> psi{1, 1};   // boundary layer widths, psi_i > 0 (3.17)
};

// phi_i in [0, 1), psi_i > 0 and finite, each with its field name and equation.
std::vector<core::Hypothesis> check(const SvsfParams& p);

// sat(Psi^-1 e) of (3.18), element-wise.
inline core::Vec2 sat_psi(const core::Vec2& e, const std::array<double, 2>& psi) {
  return {std::clamp(e(0) / psi[0], -1.0, 1.0), std::clamp(e(1) / psi[1], -1.0, 1.0)};
}

class Svsf {
 public:
  // Throws core::InvalidParameter naming the first violated rule.
  Svsf(ModelPtr model, const SvsfParams& params);
  void reset(const core::Vec2& y0);                                // x̂0 = y0 (3.106)
  const core::Vec2& step(double u, const core::Vec2& y_next);      // (3.12)-(3.16)
  const core::Vec2& estimate() const { return x_; }
  const core::Vec2& prediction() const { return x_pred_; }

 private:
  ModelPtr model_;
  SvsfParams p_;
  core::Vec2 x_ = core::Vec2::Zero(), x_pred_ = core::Vec2::Zero();
  core::Vec2 e_post_ = core::Vec2::Zero();   // ỹ_k = y_k - x̂_k (3.12)
};

// Theorem 1: x̂ = y - Lambda~ ỹ, Lambda~ = diag(1 - |sat(Psi^-1 ỹ)|) (3.19)-(3.22).
class ReformulatedSvsf {
 public:
  ReformulatedSvsf(ModelPtr model, const std::array<double, 2>& psi);
  void reset(const core::Vec2& y0);
  const core::Vec2& step(double u, const core::Vec2& y_next);
  const core::Vec2& estimate() const { return x_; }
  const core::Vec2& prediction() const { return x_pred_; }

 private:
  ModelPtr model_;
  std::array<double, 2> psi_;
  core::Vec2 x_ = core::Vec2::Zero(), x_pred_ = core::Vec2::Zero();
};

}  // namespace smcv::estimators
