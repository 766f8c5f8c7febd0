#pragma once
// A registry of studies: the CLI and the report find a scenario file's study by its `kind:`. The
// suite's own studies are analysis/studies/registry.hpp's builtin_registry(); a user's executable
// copies it, adds its own study (plant_study.hpp) and runs the CLI on it (analysis/cli/run.hpp).
#include <string>
#include <vector>

#include "analysis/common/study.hpp"

namespace smcv::analysis {

class Registry {
 public:
  Registry() = default;
  explicit Registry(std::vector<Study> studies);

  // Adds a study; throws core::InvalidParameter when its kind is empty, not an identifier or taken.
  void add(Study study);

  // Every study, in the report's order.
  const std::vector<Study>& all() const { return studies_; }
  // The study of a kind; throws core::InvalidParameter naming the allowed kinds.
  const Study& of_kind(const std::string& kind) const;
  // The study of a scenario file, by its `kind:` (and `format_version:`).
  const Study& of_file(const std::string& path) const;

 private:
  std::string allowed_kinds() const;
  std::vector<Study> studies_;
};

}  // namespace smcv::analysis
