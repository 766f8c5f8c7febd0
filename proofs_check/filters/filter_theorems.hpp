#pragma once
// Theorems 1-4 of Chapter 3 checked on one run of a CSTR (for the report, on the study's own setting:
// the real plant, a step input, the nominal model in the filters, tuned parameters). The property
// tests check the same statements on random models (tests/test_estimators.cpp).
//   Theorem 1: the SVSF with Phi = 0 (3.16) and its reformulation (3.21) give the same estimates.
//   Theorem 2: the optimal gain minimizes tr P (3.43), (3.45)-(3.46), against random gains.
//   Theorem 3: the optimal-gain SVSF equals the EKF (3.49)-(3.51).
//   Theorem 4: with bounded noise, the combined filter keeps (3.87) and, outside its layer, (3.88).
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "estimators/combined/combined_filter.hpp"
#include "estimators/kalman/ekf.hpp"
#include "plants/cstr.hpp"
#include "plants/cstr_dataset.hpp"

namespace smcv::proofs_check {

struct FilterTheoremSetting {
  plants::CstrParams nominal;            // the filters' model
  core::Mat2 R = core::Mat2::Identity(); // measurement noise covariance (3.104)
  plants::CstrDataset data;              // the run the checks use
  std::array<double, 2> rf_psi{1, 1};    // reformulated SVSF (Theorem 1)
  estimators::EkfParams ekf;             // Theorems 2, 3
  estimators::CombinedParams ca;         // Theorem 4
  unsigned long long seed = 1;           // the random gains (Theorem 2) and bounded noise (Theorem 4)
};

// One statement checked: the theorem, what was checked, what was measured, whether it holds.
struct TheoremCheck {
  std::string theorem, check, measured;
  bool holds = false;
};

std::vector<TheoremCheck> filter_theorem_checks(const FilterTheoremSetting& setting);

}  // namespace smcv::proofs_check
