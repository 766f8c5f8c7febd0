#pragma once
// The header of every scenario file: `kind:` names the study that reads it, `format_version:` the
// version of its format (today 1). The study registry (analysis/studies/registry.hpp) dispatches on
// the kind; each study's reader checks that the file is of its own kind.
#include <string>

#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"

namespace smcv::analysis {

inline constexpr int kScenarioFormatVersion = 1;

// The `kind:` of a scenario file's top level, after checking `format_version:`. Throws
// core::InvalidParameter naming the file and the key when either is missing or malformed.
std::string scenario_kind(const YAML::Node& root, const std::string& path);

// Throws core::InvalidParameter unless the file's kind is `kind`.
void require_kind(const YAML::Node& root, const std::string& path, const std::string& kind);

}  // namespace smcv::analysis
