#include "analysis/common/thesis_reference.hpp"

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

void check_thesis_block(const nlohmann::json& block, const std::string& path) {
  if (!block.is_object() || !block.contains("parameters_fnv1a")) return;
  const auto& h = block["parameters_fnv1a"];
  const bool hex = h.is_string() && h.get<std::string>().size() == 16 &&
                   h.get<std::string>().find_first_not_of("0123456789abcdef") == std::string::npos;
  if (!hex)
    throw core::InvalidParameter(fmt::format("{}.parameters_fnv1a = {}: must be 16 lower-case hex digits, the hash "
                                             "of the parameters the thesis values belong to (bounds/tune --json: "
                                             "thesis_reference.parameters_fnv1a)", path, h.dump()));
}

ThesisReference thesis_reference(const nlohmann::json& block, const nlohmann::json& parameters) {
  ThesisReference r;
  r.block = block;
  r.hash = fnv1a64(parameters.dump());
  if (block.is_object() && block.contains("parameters_fnv1a") && block["parameters_fnv1a"].is_string())
    r.stated_hash = block["parameters_fnv1a"].get<std::string>();
  r.applies = !r.stated_hash.empty() && r.stated_hash == r.hash;
  return r;
}

nlohmann::json ThesisReference::effective() const {
  if (block.is_null()) return nullptr;
  if (applies) return block;
  return nlohmann::json(stated_hash.empty() ? "parameters not stated" : "different parameters");
}

nlohmann::json ThesisReference::summary() const {
  std::string note;
  if (block.is_null())
    note = "no thesis values for this scenario";
  else if (applies)
    note = "the thesis values belong to these parameters (hash " + hash + ")";
  else if (stated_hash.empty())
    note = "the thesis block names no parameters_fnv1a: its values are not compared (these parameters: " + hash + ")";
  else
    note = "different parameters: the thesis values belong to parameters " + stated_hash + ", these are " + hash +
           "; nothing is compared with the thesis";
  const nlohmann::json text = effective();
  return {{"parameters_fnv1a", hash},
          {"thesis_parameters_fnv1a", stated_hash},
          {"applies", applies},
          {"status", text.is_string() ? text.get<std::string>() : std::string(applies ? "compared" : "no thesis values")},
          {"note", note}};
}

}  // namespace smcv::analysis
