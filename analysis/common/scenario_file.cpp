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

void require_kind(const YAML::Node& root, const std::string& path, const std::string& kind) {
  const std::string found = scenario_kind(root, path);
  if (found != kind)
    throw core::InvalidParameter(fmt::format("{}: kind: '{}' where this reader needs '{}'", path, found, kind));
}

}  // namespace smcv::analysis
