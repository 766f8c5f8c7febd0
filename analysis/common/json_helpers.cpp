#include "analysis/common/json_helpers.hpp"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

namespace smcv::analysis {

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

bool string_is(const nlohmann::json& j, std::string_view s) {
  return j.is_string() && j.get_ref<const std::string&>() == s;
}

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& h : hs)
    out.push_back({{"id", h.id}, {"equation", h.equation}, {"holds", h.holds}, {"detail", h.detail},
                   {"remedy", h.remedy}});
  return out;
}

nlohmann::json certified_json(const core::Certified& c) {
  return {{"value", c.value}, {"lo", c.lo}, {"hi", c.hi}};
}

nlohmann::json ratio_json(double ratio) { return std::isnan(ratio) ? nlohmann::json(nullptr) : nlohmann::json(ratio); }

nlohmann::json verdicts_json(const std::vector<core::Verdict>& verdicts) {
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : verdicts)
    v.push_back({{"property", x.property}, {"outcome", core::to_string(x.outcome)},
                 {"unit", x.unit}, {"margin", x.margin}, {"tolerance", x.tolerance},
                 {"tolerance_rule", x.tolerance_rule}, {"tolerance_bound", x.tolerance_bound},
                 {"meaningful", x.meaningful}, {"time_of_worst_s", x.time_of_worst}, {"detail", x.detail},
                 {"worst_ratio", ratio_json(x.worst_ratio)}});
  return v;
}

double robustness(const nlohmann::json& verdict) {
  return verdict.at("margin").get<double>() / verdict.at("tolerance_bound").get<double>();
}

nlohmann::json worst_robustness(const nlohmann::json& verdicts, bool assumptions_hold) {
  if (!assumptions_hold) return nullptr;
  const nlohmann::json* worst = nullptr;
  double value = 0;
  for (const auto& v : verdicts) {
    if (string_is(v.at("outcome"), "not applicable") || v.at("tolerance_bound").get<double>() <= 0) continue;
    const double r = robustness(v);
    if (worst == nullptr || r < value) worst = &v, value = r;
  }
  if (worst == nullptr) return nullptr;
  return {{"value", value}, {"property", worst->at("property")}};
}

}  // namespace smcv::analysis
