#pragma once
// Chapter 2: the textbook sliding-mode methods, each with its bound checked by a seeded campaign;
// subcommand verify (--runs, --seed) and the report's Chapter 2 table.
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study sliding_methods_study();

}  // namespace smcv::analysis
