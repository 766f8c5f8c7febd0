#pragma once
// The report section of a SISO scenario and the text the commands print: bounds, the campaign,
// falsification beside random runs, the reachability proof with its enclosure, and the negative
// control (undersized_gain) that both must catch.
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/study.hpp"
#include "analysis/studies/siso_csmc/simulation.hpp"

namespace smcv::analysis {

// The negative control's divisor of the controller's gains (undersized_gain) in the report and the tests.
inline constexpr double kUndersizedGain = 30;

// A run's trace as CSV: step, t, er, ydot, sigma_r, l, psi, gamma.
std::string write_siso_csv(const SisoScenario& s, const SisoRun& r, const SisoDisturbance& d);

// What reach prints, from its JSON.
std::string reach_lines(const nlohmann::json& r);

// The report's section: campaign, falsification, reachability, negative control; its claims give the
// report's exit code.
nlohmann::json siso_section(const SisoScenario& s, const ReportContext& ctx);
void siso_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
