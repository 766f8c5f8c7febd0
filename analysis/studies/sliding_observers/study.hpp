#pragma once
// Chapter 2, Section 2.2: the sliding-mode observers and Levant's differentiator (verify, simulate, report).
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study sliding_observers_study();

}  // namespace smcv::analysis
