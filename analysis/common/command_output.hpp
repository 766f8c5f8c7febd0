#pragma once
// What every subcommand does with its results: JSON to a file or stdout, and hypotheses that must
// hold before anything runs (a violated one is printed with its equation and is bad input, exit 2).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/study.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

// The JSON outputs' format (README, "Outputs"): 1 for every subcommand's JSON and report.json; the
// campaign files keep their own (campaign_runner.hpp).
inline constexpr int kOutputFormatVersion = 2;   // 2: campaign summaries list `claims` (1: `worst`)
// `j` with format_version (unless it has its own) and suite_version (the suite's version) added.
nlohmann::json with_versions(nlohmann::json j);
// `target` "-": stdout; otherwise the file; the versions added.
void write_json(const nlohmann::json& j, const std::string& target);

// Prints every violated hypothesis to stderr, then throws core::InvalidParameter if any is violated.
void require_hypotheses(const std::vector<core::Hypothesis>& hs);

// Prints every tolerance that is not meaningful at the sampling time `dt` (robot_bounds.hpp's
// coarse_tolerances()); unless `accepted` (--accept-coarse-dt) throws core::InvalidParameter (exit 2)
// naming the scenario's key `dt_key` (simulation.dt_s, simulation.dt), dt and the rule.
void require_meaningful(const std::vector<std::string>& coarse, const std::string& dt_key, double dt, bool accepted);

// One text line of a verdict: property, outcome ("holds within tolerance 0.0166 rad/s"), the margin
// and the tolerance with their unit.
std::string verdict_line(const core::Verdict& v, int width);

// The exit-code contract (README, "Exit codes") for one run: 0 every bound held, 1 a bound was exceeded,
// 2 the run's assumptions were violated (it verifies nothing, whatever its margins say).
int run_exit_code(bool assumptions_hold, bool passed);

// What verify does with a campaign summary: records where the seed came from, writes the JSON
// (--json, DIR/summary.json), prints the count line, and returns campaign_exit_code.
int finish_campaign(nlohmann::json& summary, const VerifyArgs& o, unsigned long long seed);

// The exit code of a command that --allow-unsafe let run although a hypothesis failed: 2 (it verifies
// nothing, whatever its results), said on stderr; `code` otherwise.
int unsafe_exit_code(int code, bool hypotheses_hold);

// One text line of a claim: its outcome (capitals when it is not a pass), the worst margin with its
// tolerance and run and the runs that checked it, or why no run did.
std::string claim_line(const core::Claim& c);

// The exit code of a campaign summary: 2 if any run's assumptions were violated or a claim was checked
// by no run (unless `allow_unchecked`), else 1 if a bound was exceeded in an applicable run, else 0.
// Says why on stderr.
int campaign_exit_code(const nlohmann::json& summary, bool allow_unchecked = false);

}  // namespace smcv::analysis
