#pragma once
// A campaign's claims (core::Claim), aggregated from its validated run lines, and their JSON. The
// command's text, summary.json, JUnit, the report's overview and the exit code are rendered from them.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/records.hpp"

namespace smcv::analysis {

// "|er| <= er_M after tf (5.118)" -> {"|er| <= er_M after tf", "(5.118)"}: the equation starts at the
// first "(" followed by a digit; {property, ""} when there is none.
std::pair<std::string, std::string> split_equation(const std::string& property);

// One claim per property of the runs' verdicts, in the order the first run lists them: the runs that
// checked it (holds, holds within tolerance, violated), did not reach it (not applicable), or reached it
// with their assumptions violated; the worst margin among the checking runs. Outcome: exceeded if a
// checking run violated it, else holds within tolerance / holds; not checked when no run checked it
// (assumption violated when every run that reached it had its assumptions fail). A claim no checking
// run reached carries the worst margin, bound and run of the runs whose assumptions failed, if any (to
// show what happened; its outcome says it verifies nothing).
std::vector<core::Claim> campaign_claims(const std::map<int, nlohmann::json>& lines);

nlohmann::json claims_json(const std::vector<core::Claim>& claims);
// Inverse of claims_json (a summary read back by the report); throws nlohmann's errors on a bad array.
std::vector<core::Claim> claims_from_json(const nlohmann::json& claims);

// Sets `reason` of the summary's claims that no run reached (not checked, no assumption failure): the
// study's cause and fix, in its scenario keys.
void explain_unchecked(nlohmann::json& summary, const std::string& reason);

// The claims that no run checked.
int not_checked(const std::vector<core::Claim>& claims);

}  // namespace smcv::analysis
