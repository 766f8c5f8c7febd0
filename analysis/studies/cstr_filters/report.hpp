#pragma once
// The report's Chapter 3 section: the filter study under the stated and the alternative noise
// reading, analogs of Tables 3.2, 3.3, 3.4 and A.1 beside the thesis's values, and figures like
// Figs. 3.3-3.4.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/report/document.hpp"

namespace smcv::analysis {

// `exit_code` becomes 1 if a theorem check or Theorem 5 fails on the study.
// What every thesis value of Chapter 3 (tuned parameters, J, c_error) depends on: the whole study,
// the scenario file's content but its name, description and thesis block.
nlohmann::json cstr_parameters(const std::string& path);

// The report's section; its claims (theorem checks, Theorem 5) give the report's exit code.
nlohmann::json cstr_section(const std::string& path, bool progress, const std::filesystem::path& fig_dir);
void cstr_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
