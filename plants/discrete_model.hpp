#pragma once
// What a filter of Chapter 3 knows about its plant: the nominal discrete model x_k+1 = f̆(x_k, u_k)
// (3.5) and, for the EKF and the optimal-gain SVSF, its Jacobian d f̆ / dx. Two states, one input.
// A plant offers it beside its own model (plants/cstr_filter_model.hpp); the filters take it as
// estimators::FilterModel.
#include "core/types.hpp"

namespace smcv::plants {

class DiscreteModel {
 public:
  virtual ~DiscreteModel() = default;
  virtual core::Vec2 predict(const core::Vec2& x, double u) const = 0;     // f̆(x, u)
  virtual core::Mat2 jacobian(const core::Vec2& x, double u) const = 0;    // d f̆ / dx
};

}  // namespace smcv::plants
