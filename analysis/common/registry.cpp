#include "analysis/common/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/yaml_node.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

Registry::Registry(std::vector<Study> studies) {
  for (auto& s : studies) add(std::move(s));
}

void Registry::add(Study study) {
  if (!is_identifier(study.kind))
    throw core::InvalidParameter(fmt::format("a study's kind '{}': must be an identifier (letters, digits, _)", study.kind));
  for (const auto& s : studies_)
    if (s.kind == study.kind)
      throw core::InvalidParameter(fmt::format("a study's kind '{}': already registered ({})", study.kind, s.title));
  studies_.push_back(std::move(study));
}

std::string Registry::allowed_kinds() const {
  std::vector<std::string> kinds;
  for (const auto& s : studies_) kinds.push_back(s.kind);
  return fmt::format("{}", fmt::join(kinds, ", "));
}

const Study& Registry::of_kind(const std::string& kind) const {
  for (const auto& s : studies_)
    if (s.kind == kind) return s;
  throw core::InvalidParameter(fmt::format("kind: '{}' is not a study (allowed: {})", kind, allowed_kinds()));
}

const Study& Registry::of_file(const std::string& path) const {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap() || !root["kind"])
    throw core::InvalidParameter(fmt::format("{}: kind: missing key (allowed: {})", path, allowed_kinds()));
  const std::string kind = scenario_kind(root, path);
  for (const auto& s : studies_)
    if (s.kind == kind) return s;
  throw core::InvalidParameter(fmt::format("{}: kind: '{}' is not a study (allowed: {})", path, kind, allowed_kinds()));
}

}  // namespace smcv::analysis
