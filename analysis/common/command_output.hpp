#pragma once
// What every subcommand does with its results: JSON to a file or stdout, and hypotheses that must
// hold before anything runs (a violated one is printed with its equation and is bad input, exit 2).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/records.hpp"

namespace smcv::analysis {

// `target` "-": stdout; otherwise the file.
void write_json(const nlohmann::json& j, const std::string& target);

// Prints every violated hypothesis to stderr, then throws core::InvalidParameter if any is violated.
void require_hypotheses(const std::vector<core::Hypothesis>& hs);

}  // namespace smcv::analysis
