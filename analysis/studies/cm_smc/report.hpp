#pragma once
// The report section of the CSTR study: Table 4.3 under the scenario's units and under the literal
// reading (mol/l, minutes), Theorem 6's checks, figures like Fig. 4.6.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/report/document.hpp"

namespace smcv::analysis {

nlohmann::json cm_smc_section(const std::string& path, bool progress, const std::filesystem::path& fig_dir,
                              long long max_steps, int& exit_code);
void cm_smc_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
