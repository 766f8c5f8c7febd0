#pragma once
// Chapter 4, Section 4.1: online NARX identification with min-LS and predictive control on the
// three-tank system; subcommand compare and the report section.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study model_free_study();

}  // namespace smcv::analysis
