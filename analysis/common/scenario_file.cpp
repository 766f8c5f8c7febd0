#include "analysis/common/scenario_file.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::analysis {

std::string scenario_kind(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) throw core::InvalidParameter(fmt::format("{}: a scenario file must be a YAML map", path));
  if (!root["kind"] || !root["kind"].IsScalar())
    throw core::InvalidParameter(fmt::format("{}: kind: missing key (the study that reads the file)", path));
  if (!root["format_version"])
    throw core::InvalidParameter(fmt::format("{}: format_version: missing key (must be {})", path,
                                             kScenarioFormatVersion));
  const YAML::Node v = root["format_version"];
  if (!v.IsScalar() || v.Scalar() != std::to_string(kScenarioFormatVersion))
    throw core::InvalidParameter(fmt::format("{}: format_version: '{}' is not supported (must be {})", path,
                                             v.IsScalar() ? v.Scalar() : std::string("<not a scalar>"),
                                             kScenarioFormatVersion));
  return root["kind"].Scalar();
}

bool is_safe_file_stem(const std::string& text) {
  if (text.empty() || text.size() > 200 || text[0] == '.' || text[0] == '-') return false;
  for (char c : text)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
          c == '.'))
      return false;
  return true;
}

bool is_identifier(const std::string& text) { return text.size() <= 64 && is_safe_file_stem(text); }

std::string require_identifier(const std::string& field, const std::string& text) {
  if (!is_identifier(text))
    throw core::InvalidParameter(fmt::format(
        "{}: '{}' must be 1-64 characters of A-Z a-z 0-9 _ - . not starting with '.' or '-' (it names "
        "output files and figure labels)", field, text));
  return text;
}

void require_kind(const YAML::Node& root, const std::string& path, const std::string& kind) {
  const std::string found = scenario_kind(root, path);
  if (found != kind)
    throw core::InvalidParameter(fmt::format("{}: kind: '{}' where this reader needs '{}'", path, found, kind));
}

void require_hypotheses_at(const std::string& path, const std::vector<core::Hypothesis>& hypotheses) {
  for (const auto& h : hypotheses)
    if (!h.holds) throw core::InvalidParameter(fmt::format("{}: {}: {}, {}", path, h.id, h.detail, h.equation));
}

}  // namespace smcv::analysis
