#pragma once
// The report's section for a robot scenario of Section 5.1 (Propositions 16, 17, the pick-and-place
// task): every bound beside the thesis's value, the nominal run, the campaign, and figures like
// Figs. 5.6-5.8.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/report/document.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"

namespace smcv::analysis {

// `exit_code` becomes 2 if a hypothesis is violated, 1 if a bound was exceeded.
nlohmann::json robot_section(const Scenario& s, int runs, bool progress, const std::filesystem::path& fig_dir,
                             int& exit_code, Engine engine = Engine::kBatched);
// The section's tables and figures as document blocks.
void robot_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
