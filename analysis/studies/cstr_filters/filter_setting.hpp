#pragma once
// A Chapter 3 filter with its parameters, as the tuning and the test protocol handle them.
#include <nlohmann/json.hpp>

#include "estimators/combined/combined_filter.hpp"
#include "estimators/kalman/ekf.hpp"
#include "estimators/svsf/svsf.hpp"

namespace smcv::analysis {

enum class FilterKind { kEkf, kSvsf, kRf, kCa };   // RF: reformulated SVSF (Theorem 1), for Theorem 5
const char* to_string(FilterKind kind);

// One filter with its parameters (only the block of its kind is used).
struct FilterSetting {
  FilterKind kind = FilterKind::kEkf;
  estimators::EkfParams ekf;
  estimators::SvsfParams svsf;    // RF uses psi only
  estimators::CombinedParams ca;
};
nlohmann::json parameters_json(const FilterSetting& f);

// The parameter rules of the filter's kind (svsf.*, ekf.Q, ca.*), each with its equation.
std::vector<core::Hypothesis> check(const FilterSetting& f);

}  // namespace smcv::analysis
