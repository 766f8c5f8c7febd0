#pragma once
// Chapter 3: SVSF, its reformulation, the optimal-gain SVSF (= EKF) and the combined filter on the
// CSTR, tuned on training models (Section 3.4) and tested (Section 3.5.2); subcommand tune and the
// report section.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study cstr_filters_study();

}  // namespace smcv::analysis
