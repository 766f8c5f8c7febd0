#pragma once
// The report section of the study, Chapter 2 sliding-mode methods: the checks of every method (also
// verify's --json), the explicit/implicit comparison, the document.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "analysis/common/study.hpp"
#include "analysis/report/document.hpp"
#include "analysis/studies/sliding_methods/scenario.hpp"

namespace smcv::analysis {

nlohmann::json sliding_methods_json(const SlidingMethodsScenario& s, unsigned long long seed, int runs);
void sliding_methods_document(const nlohmann::json& sec, Document& doc);
nlohmann::json sliding_methods_section(const std::string& path, const ReportContext& c);

}  // namespace smcv::analysis
