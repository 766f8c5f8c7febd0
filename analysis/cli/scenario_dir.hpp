#pragma once
// Where the built-in scenarios are: found relative to the executable, so that a moved or installed
// tree still runs `smcverify report` (no build-time absolute path).
#include <string>

namespace smcv::analysis {

// `explicit_dir` (from --scenarios) when given; else <exe>/../share/smcverify/scenarios (installed:
// bin/smcverify) or <exe>/share/smcverify/scenarios (build tree). Throws core::InvalidParameter
// naming the places it looked when none holds the scenarios.
std::string builtin_scenario_dir(const std::string& explicit_dir);

}  // namespace smcv::analysis
