#pragma once
// Chapter 4, Section 4.2: the chattering-mitigated SMC on the CSTR; subcommand compare and the report section.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study cm_smc_study();

}  // namespace smcv::analysis
