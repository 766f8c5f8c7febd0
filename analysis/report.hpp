#pragma once
// The bound report: report.json (source of truth), report.md and a self-contained index.html
// with gnuplot SVG figures inlined.
#include <string>
#include <vector>

namespace smcv::analysis {

// Scenario paths; empty: the built-in scenarios that reproduce the thesis. Returns the exit code
// (0 all holds, 1 a bound was exceeded in a campaign).
int write_report(std::vector<std::string> scenarios, const std::string& out_dir, int runs,
                 bool progress);

}  // namespace smcv::analysis
