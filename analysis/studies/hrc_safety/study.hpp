#pragma once
// Section 5.2: the human-robot safety concept (contour graph, stop zone, Algorithm 4, Theorems 19-20,
// Proposition 21); subcommands bounds, simulate, verify and the report section.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study hrc_safety_study();

}  // namespace smcv::analysis
