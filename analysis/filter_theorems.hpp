#pragma once
// Theorems 1-4 of Chapter 3 checked on the study's own setting (the real CSTR, a +5 K step, the
// nominal model in the filters, the tuned parameters of training model I), for the report. The
// property tests check the same statements on random models (tests/test_estimators.cpp).
#include <nlohmann/json.hpp>

#include "analysis/filter_tuning.hpp"

namespace smcv::analysis {

// Rows {theorem, check, measured, holds}.
nlohmann::json filter_theorem_checks(const CstrStudy& study, const StudyResult& result);

}  // namespace smcv::analysis
