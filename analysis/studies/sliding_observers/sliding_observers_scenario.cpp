#include "analysis/studies/sliding_observers/sliding_observers_scenario.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/study.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

SlidingObserversScenario load_sliding_observers_scenario(const std::string& path, long long max_steps) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "sliding_observers");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "campaign", "differentiator"});
  SlidingObserversScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  const Node c = top.child("campaign");
  c.allow({"seed", "runs"});
  s.seed = static_cast<unsigned long long>(c.integer("seed", 0, kMaxSeed));
  s.runs = static_cast<int>(c.integer("runs", 1, 10000, "runs per observer"));
  const Node d = top.child("differentiator");
  d.allow({"L", "t_end_s", "taus", "noises", "noise_tau", "exponent_tolerance"});
  auto& f = s.differentiator;
  f.L = d.number("L");
  if (!(f.L > 0)) throw core::InvalidParameter("differentiator.L", f.L, "must be > 0 (the Lipschitz constant of f^(n))", "(2.184)");
  f.t_end = d.number("t_end_s");
  if (!(f.t_end > 0)) throw core::InvalidParameter("differentiator.t_end_s", f.t_end, "must be > 0", "scenario format");
  auto steps = [&](const std::vector<double>& v, const char* key) {
    std::set<double> distinct;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] > 0))
        throw core::InvalidParameter(fmt::format("differentiator.{}[{}]", key, i), v[i], "must be > 0", "(2.185)-(2.188)");
      distinct.insert(v[i]);
    }
    if (distinct.size() != v.size())
      throw core::InvalidParameter(fmt::format("differentiator.{}: values must be distinct (a fitted slope needs them)", key));
  };
  f.taus = d.numbers("taus", 2, 12);
  steps(f.taus, "taus");
  f.noises = d.numbers("noises", 2, 12);
  steps(f.noises, "noises");
  f.noise_tau = d.number("noise_tau");
  steps({f.noise_tau}, "noise_tau");
  s.exponent_tolerance = d.number("exponent_tolerance");
  if (!(s.exponent_tolerance > 0))
    throw core::InvalidParameter("differentiator.exponent_tolerance", s.exponent_tolerance, "must be > 0", "scenario format");
  const double smallest = std::min(*std::min_element(f.taus.begin(), f.taus.end()), f.noise_tau);
  require_steps("differentiator.t_end_s / the smallest of differentiator.taus and differentiator.noise_tau", f.t_end / smallest, max_steps);
  return s;
}

}  // namespace smcv::analysis
