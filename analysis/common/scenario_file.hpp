#pragma once
// The header of every scenario file: `kind:` names the study that reads it, `format_version:` the
// version of its format (today 1). The study registry (analysis/studies/registry.hpp) dispatches on
// the kind; each study's reader checks that the file is of its own kind.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

inline constexpr int kScenarioFormatVersion = 1;

// The `kind:` of a scenario file's top level, after checking `format_version:`. Throws
// core::InvalidParameter naming the file and the key when either is missing or malformed.
std::string scenario_kind(const YAML::Node& root, const std::string& path);

// A name that becomes part of a file name or of a figure script (the scenario's `name:`, waypoint
// names): 1-64 characters of A-Z a-z 0-9 _ - ., not starting with '.' or '-'. Throws
// core::InvalidParameter naming the field otherwise, so no scenario text can leave the output folder
// as a path or reach a script as code.
bool is_identifier(const std::string& text);
// The same character rule without the length limit (up to 200): a file name built from identifiers.
bool is_safe_file_stem(const std::string& text);
std::string require_identifier(const std::string& field, const std::string& text);

// Throws core::InvalidParameter naming `path` (the scenario key the parameters came from), the first
// failing hypothesis, its detail and its equation.
void require_hypotheses_at(const std::string& path, const std::vector<core::Hypothesis>& hypotheses);

// Throws core::InvalidParameter unless the file's kind is `kind`.
void require_kind(const YAML::Node& root, const std::string& path, const std::string& kind);

}  // namespace smcv::analysis
