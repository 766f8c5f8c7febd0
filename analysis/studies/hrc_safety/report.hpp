#pragma once
// The report's section for a safety scenario (Proposition 21): the recomputed bounds beside the
// thesis, the nominal run, the campaign and its negative control, and figures like Figs. 5.9-5.14.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/report/document.hpp"
#include "analysis/studies/hrc_safety/scenario.hpp"

namespace smcv::analysis {

nlohmann::json safety_section(const SafetyScenario& s, int runs, bool progress,
                              const std::filesystem::path& fig_dir, int& exit_code, Engine engine = Engine::kBatched);
// The section's tables and figures as document blocks.
void safety_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
