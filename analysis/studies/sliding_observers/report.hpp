#pragma once
// The report section of the study, Section 2.2 observers: the checks of every observer and the
// differentiator's exponents (also verify's --json), the figures, the document.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "analysis/common/study.hpp"
#include "analysis/report/document.hpp"
#include "analysis/studies/sliding_observers/scenario.hpp"

namespace smcv::analysis {

nlohmann::json sliding_observers_json(const SlidingObserversScenario& s, unsigned long long seed, int runs, bool progress);
void sliding_observers_document(const nlohmann::json& sec, Document& doc);
nlohmann::json sliding_observers_section(const std::string& path, const ReportContext& c);

}  // namespace smcv::analysis
