#pragma once
// What every filter of Chapter 3 knows about the plant: the nominal discrete model f̆ (3.5) and,
// for the EKF and the optimal-gain SVSF, its Jacobian. Measurements are y = x + r (3.2), n = 2.
#include <memory>
#include <utility>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "plants/cstr.hpp"

namespace smcv::estimators {

class FilterModel {
 public:
  virtual ~FilterModel() = default;
  virtual core::Vec2 predict(const core::Vec2& x, double u) const = 0;     // f̆(x, u)
  virtual core::Mat2 jacobian(const core::Vec2& x, double u) const = 0;    // d f̆ / dx
};

// Filters own their model: shared, immutable, so a filter can never outlive it (a reference member
// dangled when the model was a temporary).
using ModelPtr = std::shared_ptr<const FilterModel>;

// The model, or core::InvalidParameter if there is none.
inline ModelPtr require_model(ModelPtr model) {
  if (!model) throw core::InvalidParameter("filter model: null; a filter needs the nominal model of (3.5)");
  return model;
}

// The CSTR (3.102) with the parameters the filter believes (the nominal ones in Section 3.5).
class CstrFilterModel final : public FilterModel {
 public:
  explicit CstrFilterModel(const plants::CstrParams& p) : p_(p) {}
  core::Vec2 predict(const core::Vec2& x, double u) const override { return plants::cstr_step(p_, x, u); }
  core::Mat2 jacobian(const core::Vec2& x, double) const override { return plants::cstr_step_jacobian(p_, x); }

 private:
  plants::CstrParams p_;
};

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
