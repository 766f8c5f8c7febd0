#pragma once
// What every filter of Chapter 3 knows about the plant: the nominal discrete model f̆ (3.5) and,
// for the EKF and the optimal-gain SVSF, its Jacobian (plants/discrete_model.hpp; each plant offers its
// own beside its model). Measurements are y = x + r (3.2), n = 2.
#include <memory>
#include <utility>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "plants/discrete_model.hpp"

namespace smcv::estimators {

using FilterModel = plants::DiscreteModel;   // f̆ (3.5) and its Jacobian

// Filters own their model: shared, immutable, so a filter can never outlive it (a reference member
// dangled when the model was a temporary).
using ModelPtr = std::shared_ptr<const FilterModel>;

// The model, or core::InvalidParameter if there is none.
inline ModelPtr require_model(ModelPtr model) {
  if (!model) throw core::InvalidParameter("filter model: null; a filter needs the nominal model of (3.5)");
  return model;
}

// Why a filter stopped trusting its numbers: reported instead of producing NaN.
struct FilterHealth {
  bool ok = true;
  long step = -1;            // the step at which it failed
  const char* what = "";     // static text
  void fail(long k, const char* reason) {
    if (ok) ok = false, step = k, what = reason;
  }
};

}  // namespace smcv::estimators
