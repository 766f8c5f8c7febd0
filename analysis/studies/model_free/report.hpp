#pragma once
// The report section of a model-free scenario: the compare results beside Table 4.2, the free-run
// test of Fig. 4.4a, ||Delta Z|| of Fig. 4.4b, the constrained runs of Fig. 4.5, as figures.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/report/document.hpp"

namespace smcv::analysis {

nlohmann::json model_free_section(const std::string& path, bool progress, const std::filesystem::path& fig_dir,
                                  long long max_steps);
void model_free_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
