#include "analysis/studies/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/yaml_node.hpp"
#include "analysis/studies/cm_smc/study.hpp"
#include "analysis/studies/constrained_smc/study.hpp"
#include "analysis/studies/cstr_filters/study.hpp"
#include "analysis/studies/hrc_safety/study.hpp"
#include "analysis/studies/incremona/study.hpp"
#include "analysis/studies/model_free/study.hpp"
#include "analysis/studies/siso_csmc/study.hpp"
#include "analysis/studies/sliding_methods/study.hpp"
#include "analysis/studies/sliding_observers/study.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

const std::vector<Study>& studies() {
  static const std::vector<Study> all = {
      constrained_smc_study(),   // Section 5.1
      hrc_safety_study(),        // Section 5.2
      cstr_filters_study(),      // Chapter 3
      model_free_study(),        // Chapter 4, Section 4.1
      cm_smc_study(),            // Chapter 4, Section 4.2
      sliding_methods_study(),   // Chapter 2
      sliding_observers_study(), // Chapter 2, Section 2.2
      incremona_study(),         // Section 5.1.1
      siso_csmc_study(),         // Section 5.1.2, falsification and reachability
  };
  return all;
}

namespace {

std::string allowed_kinds() {
  std::vector<std::string> kinds;
  for (const auto& s : studies()) kinds.push_back(s.kind);
  return fmt::format("{}", fmt::join(kinds, ", "));
}

}  // namespace

const Study& study_of_kind(const std::string& kind) {
  for (const auto& s : studies())
    if (s.kind == kind) return s;
  throw core::InvalidParameter(fmt::format("kind: '{}' is not a study (allowed: {})", kind, allowed_kinds()));
}

const Study& study_of_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap() || !root["kind"])
    throw core::InvalidParameter(fmt::format("{}: kind: missing key (allowed: {})", path, allowed_kinds()));
  const std::string kind = scenario_kind(root, path);
  for (const auto& s : studies())
    if (s.kind == kind) return s;
  throw core::InvalidParameter(
      fmt::format("{}: kind: '{}' is not a study (allowed: {})", path, kind, allowed_kinds()));
}

}  // namespace smcv::analysis
