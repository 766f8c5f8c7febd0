#pragma once
// The report section of the study, Section 5.1.1: the domain-of-attraction campaign and its claims (also
// verify's --json), the comparison with Algorithm 3 (compare's --json), the figures,
// the document.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "analysis/common/study.hpp"
#include "analysis/report/document.hpp"
#include "analysis/studies/incremona/incremona_runs.hpp"
#include "analysis/studies/incremona/scenario.hpp"

namespace smcv::analysis {

// The comparison Section 5.1.1 argues in words, as scenarios.
nlohmann::json incremona_comparison(const IncremonaScenario& s, LoopResult* inc_trace, LoopResult* a3_trace);
nlohmann::json incremona_domain_json(const IncremonaScenario& s, unsigned long long seed, int runs);
// The S_I campaign's three claims: exceeded when a run broke one.
std::vector<SectionClaim> incremona_domain_claims(const nlohmann::json& d);
void incremona_document(const nlohmann::json& sec, Document& doc);
nlohmann::json incremona_section(const std::string& path, const ReportContext& c);

}  // namespace smcv::analysis
