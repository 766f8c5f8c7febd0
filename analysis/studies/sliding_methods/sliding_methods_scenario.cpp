#include "analysis/studies/sliding_methods/sliding_methods_scenario.hpp"

#include "analysis/common/scenario_file.hpp"

namespace smcv::analysis {

SlidingMethodsScenario load_sliding_methods_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "sliding_methods");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "campaign"});
  SlidingMethodsScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  const Node c = top.child("campaign");
  c.allow({"seed", "runs"});
  s.seed = static_cast<unsigned long long>(c.integer("seed", 0, kMaxSeed));
  s.runs = static_cast<int>(c.integer("runs", 1, 10000, "runs per method"));
  return s;
}

}  // namespace smcv::analysis
