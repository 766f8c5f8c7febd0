#pragma once
// The CSTR (3.102) as its filters see it: the Euler step with the parameters the filter believes (the
// nominal ones in Section 3.5) and its Jacobian.
#include "plants/cstr.hpp"
#include "plants/discrete_model.hpp"

namespace smcv::plants {

class CstrFilterModel final : public DiscreteModel {
 public:
  explicit CstrFilterModel(const CstrParams& p) : p_(p) {}
  core::Vec2 predict(const core::Vec2& x, double u) const override { return cstr_step(p_, x, u); }
  core::Mat2 jacobian(const core::Vec2& x, double) const override { return cstr_step_jacobian(p_, x); }

 private:
  CstrParams p_;
};

}  // namespace smcv::plants
