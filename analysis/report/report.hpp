#pragma once
// The bound report: report.json (source of truth), report.md and a self-contained index.html
// with gnuplot SVG figures inlined. Each scenario's section comes from its study (by `kind:`).
#include <string>
#include <vector>

#include "analysis/common/registry.hpp"

namespace smcv::analysis {

// Scenario paths, each read by the study of its kind in `registry`; empty: every registered study's
// built-in scenarios (in `scenario_dir`), which reproduce the thesis. Returns the exit code (0 all holds, 1 a bound was exceeded, 2 a hypothesis was violated).
// `junit`: also JUnit XML there (one suite per section: its campaigns' properties and its checks).
int write_report(const Registry& registry, std::vector<std::string> scenarios, const std::string& out_dir, int runs, bool progress,
                 const std::string& scenario_dir, long long max_steps = kDefaultMaxSteps, const std::string& junit = "",
                 Engine engine = Engine::kBatched);

}  // namespace smcv::analysis
