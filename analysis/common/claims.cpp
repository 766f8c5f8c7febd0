#include "analysis/common/claims.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"

namespace smcv::analysis {

using core::Claim;
using core::ClaimOutcome;
using nlohmann::json;

std::pair<std::string, std::string> split_equation(const std::string& property) {
  for (std::size_t k = 0; k + 1 < property.size(); ++k)
    if (property[k] == '(' && std::isdigit(static_cast<unsigned char>(property[k + 1]))) {
      std::size_t end = k;
      while (end > 0 && property[end - 1] == ' ') --end;
      return {property.substr(0, end), property.substr(k)};
    }
  return {property, ""};
}

namespace {

// The worst of one claim over a set of runs: its smallest margin (with tolerance and run), smallest
// bound, largest value / bound, and the worst outcome seen (exceeded > within tolerance > holds).
struct Worst {
  int runs = 0;
  double margin = 0, tolerance = 0, bound = 0, ratio = std::numeric_limits<double>::quiet_NaN();
  int run = -1;
  ClaimOutcome outcome = ClaimOutcome::kHolds;
  void add(const json& v, int index) {
    const double m = v.at("margin").get<double>(), b = v.at("tolerance_bound").get<double>();
    if (runs == 0 || m < margin) margin = m, tolerance = v.at("tolerance").get<double>(), run = index;
    if (runs == 0 || b < bound) bound = b;
    ++runs;
    const json& r = v.at("worst_ratio");
    if (r.is_number() && (std::isnan(ratio) || r.get<double>() > ratio)) ratio = r.get<double>();
    const std::string& o = v.at("outcome").get_ref<const std::string&>();
    if (o == "violated") outcome = ClaimOutcome::kExceeded;
    else if (o == "holds within tolerance" && outcome == ClaimOutcome::kHolds) outcome = ClaimOutcome::kHoldsWithinTolerance;
  }
};

}  // namespace

std::vector<Claim> campaign_claims(const std::map<int, json>& lines) {
  std::vector<Claim> claims;
  std::vector<std::pair<Worst, Worst>> worst;   // (runs that checked it, runs whose assumptions failed)
  std::map<std::string, std::size_t> at;
  for (const auto& [index, line] : lines) {
    const bool assumptions = line.at("assumptions_hold").get<bool>();
    for (const auto& v : line.at("verdicts")) {
      const std::string& property = v.at("property").get_ref<const std::string&>();
      auto [it, fresh] = at.try_emplace(property, claims.size());
      if (fresh) {
        Claim c;
        c.id = property;
        std::tie(c.statement, c.equation) = split_equation(property);
        c.unit = v.at("unit").get<std::string>();
        claims.push_back(std::move(c));
        worst.emplace_back();
      }
      Claim& c = claims[it->second];
      if (string_is(v.at("outcome"), "not applicable")) ++c.runs_unreached;
      else if (!assumptions) ++c.runs_assumption_failed, worst[it->second].second.add(v, index);
      else ++c.runs_checked, worst[it->second].first.add(v, index);
    }
  }
  for (std::size_t k = 0; k < claims.size(); ++k) {
    Claim& c = claims[k];
    // A claim no checking run reached shows what the runs whose assumptions failed saw, if any.
    const Worst& w = c.runs_checked > 0 ? worst[k].first : worst[k].second;
    c.worst_margin = w.margin, c.tolerance = w.tolerance, c.bound = w.bound, c.worst_ratio = w.ratio, c.worst_run = w.run;
    if (c.runs_checked > 0) {
      c.outcome = w.outcome;
    } else if (c.runs_assumption_failed > 0 && c.runs_unreached == 0) {
      c.outcome = ClaimOutcome::kAssumptionViolated;
      c.reason = "every run that reached it had its assumptions violated (the margins shown are theirs)";
    } else {
      c.outcome = ClaimOutcome::kNotChecked;
      c.reason = c.runs_assumption_failed == 0
                     ? fmt::format("no run reached it: all {} runs ended before it applied or never met its condition",
                                   c.runs_unreached)
                     : "no run with its assumptions held reached it";
    }
  }
  return claims;
}

json claims_json(const std::vector<Claim>& claims) {
  json out = json::array();
  for (const auto& c : claims) {
    const bool checked = c.worst_run >= 0;   // some run reached it (checked, or with its assumptions failed)
    json& j = out.emplace_back(json::object());
    j["id"] = c.id;
    j["statement"] = c.statement;
    j["equation"] = c.equation;
    j["unit"] = c.unit;
    j["outcome"] = core::to_string(c.outcome);
    j["bound"] = checked ? json(c.bound) : json(nullptr);
    j["worst_ratio"] = ratio_json(c.worst_ratio);   // null when no value / bound was seen
    j["worst_margin"] = checked ? json(c.worst_margin) : json(nullptr);
    j["tolerance"] = checked ? json(c.tolerance) : json(nullptr);
    j["worst_run"] = checked ? json(c.worst_run) : json(nullptr);
    j["runs_checked"] = c.runs_checked;
    j["runs_unreached"] = c.runs_unreached;
    j["runs_assumption_failed"] = c.runs_assumption_failed;
    j["reason"] = c.reason;
  }
  return out;
}

std::vector<Claim> claims_from_json(const json& claims) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto number = [&](const json& j, const char* key) { return j.at(key).is_null() ? nan : j.at(key).get<double>(); };
  std::vector<Claim> out;
  for (const auto& j : claims) {
    Claim c;
    c.id = j.at("id").get<std::string>();
    c.statement = j.at("statement").get<std::string>();
    c.equation = j.at("equation").get<std::string>();
    c.unit = j.at("unit").get<std::string>();
    const std::string outcome = j.at("outcome").get<std::string>();
    for (auto o : {ClaimOutcome::kHolds, ClaimOutcome::kHoldsWithinTolerance, ClaimOutcome::kExceeded,
                   ClaimOutcome::kNotChecked, ClaimOutcome::kAssumptionViolated, ClaimOutcome::kNotCertified})
      if (outcome == core::to_string(o)) c.outcome = o;
    c.bound = number(j, "bound");
    c.worst_ratio = number(j, "worst_ratio");
    c.worst_margin = number(j, "worst_margin");
    c.tolerance = number(j, "tolerance");
    c.worst_run = j.at("worst_run").is_null() ? -1 : j.at("worst_run").get<int>();
    c.runs_checked = j.at("runs_checked").get<int>();
    c.runs_unreached = j.at("runs_unreached").get<int>();
    c.runs_assumption_failed = j.at("runs_assumption_failed").get<int>();
    c.reason = j.at("reason").get<std::string>();
    out.push_back(std::move(c));
  }
  return out;
}

void explain_unchecked(json& summary, const std::string& reason) {
  for (auto& c : summary.at("claims"))
    if (c.at("outcome") == core::to_string(ClaimOutcome::kNotChecked) && c.at("runs_assumption_failed") == 0)
      c["reason"] = reason;
}

int not_checked(const std::vector<Claim>& claims) {
  int n = 0;
  for (const auto& c : claims) n += c.outcome == ClaimOutcome::kNotChecked;
  return n;
}

}  // namespace smcv::analysis
