#pragma once
// Section 5.1: constrained SMC (Algorithms 2, 3) on the two-link robot, Theorems 8, 12, 14,
// Corollary 15; subcommands bounds, simulate, verify and the report section.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study constrained_smc_study();

}  // namespace smcv::analysis
