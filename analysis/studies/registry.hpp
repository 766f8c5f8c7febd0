#pragma once
// The registry of studies: the CLI and the report find a scenario file's study by its `kind:`.
// Adding a study: its own folder, a `Study <name>_study()` there, and one line in registry.cpp.
#include <string>
#include <vector>

#include "analysis/common/study.hpp"

namespace smcv::analysis {

// Every registered study, in the report's order.
const std::vector<Study>& studies();

// The study of a kind; throws core::InvalidParameter naming the allowed kinds.
const Study& study_of_kind(const std::string& kind);

// The study of a scenario file, by its `kind:` (and `format_version:`).
const Study& study_of_file(const std::string& path);

}  // namespace smcv::analysis
