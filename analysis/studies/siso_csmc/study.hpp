#pragma once
#include "analysis/common/study.hpp"

namespace smcv::analysis {

// Section 5.1.2: the relative-degree-two SISO family under Algorithm 2 or 3 (bounds, simulate, verify,
// falsify, reach, report).
Study siso_csmc_study();

}  // namespace smcv::analysis
