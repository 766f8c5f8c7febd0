#pragma once
// The report section of the CSTR study: Table 4.3 under the scenario's units and under the literal
// reading (mol/l, minutes), Theorem 6's checks, figures like Fig. 4.6.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

nlohmann::json cm_smc_section(const std::string& path, bool progress, const std::filesystem::path& fig_dir,
                              long long max_steps, int& exit_code);
std::string cm_smc_markdown(const nlohmann::json& sec);

}  // namespace smcv::analysis
