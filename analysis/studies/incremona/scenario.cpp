#include "analysis/studies/incremona/scenario.hpp"

#include <set>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

IncremonaScenario load_incremona_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "incremona");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "plant", "incremona", "algorithm3", "comparison", "campaign"});
  IncremonaScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");

  const Node plant = top.child("plant");
  plant.allow({"Psi_M", "Gamma_m", "Gamma_M"});
  auto& L = s.law;
  L.Psi_M = plant.number("Psi_M"), L.Gamma_m = plant.number("Gamma_m"), L.Gamma_M = plant.number("Gamma_M");
  const Node inc = top.child("incremona");
  inc.allow({"alpha", "s1", "s2", "smoothing_delta"});
  L.alpha = inc.number("alpha");
  const Range s1 = inc.range("s1"), s2 = inc.range("s2");
  L.s1_lo = s1[0], L.s1_hi = s1[1], L.s2_lo = s2[0], L.s2_hi = s2[1];
  for (const auto& h : controllers::check(L))
    if (!h.holds) throw InvalidParameter(fmt::format("incremona / plant: {} violated: {} ({})", h.id, h.detail, h.equation));
  s.smoothing_delta = inc.number("smoothing_delta");
  if (!(s.smoothing_delta > 0))
    throw InvalidParameter("incremona.smoothing_delta", s.smoothing_delta, "must be > 0 (the smoothed variant's layer)", "(5.10)");

  const Node a3 = top.child("algorithm3");
  std::set<std::string> keys;
  for (const auto& [name, member] : controllers::kCsmcFields)
    if (std::string(name) != "Psi_M" && std::string(name) != "Gamma_m" && std::string(name) != "Gamma_M") keys.insert(name);
  for (const auto& field : controllers::kCsmcConstraintFields) keys.insert(field.first);
  a3.allow(keys);
  for (const auto& [name, member] : controllers::kCsmcFields)
    if (keys.count(name)) s.algorithm3.*member = a3.number(name);
  for (const auto& [name, member] : controllers::kCsmcConstraintFields) s.algorithm3.*member = a3.per_constraint(name);
  s.algorithm3.Psi_M = L.Psi_M, s.algorithm3.Gamma_m = L.Gamma_m, s.algorithm3.Gamma_M = L.Gamma_M;
  for (const auto& h : controllers::check(s.algorithm3))
    if (!h.holds) throw InvalidParameter(fmt::format("algorithm3: {} ({})", h.detail, h.equation));

  const Node c = top.child("comparison");
  c.allow({"dt", "t_end", "sigma1_0", "sigma2_0", "ramp"});
  s.dt = c.number("dt"), s.t_end = c.number("t_end");
  if (!(s.dt > 0 && s.dt <= 1e-2)) throw InvalidParameter("comparison.dt", s.dt, "must be in (0, 0.01]", "explicit Euler");
  if (!(s.t_end > 0 && s.t_end / s.dt <= 1e7))
    throw InvalidParameter("comparison.t_end", s.t_end, fmt::format("must be > 0 with t_end / dt <= 1e7 steps (dt = {})", s.dt),
                           "absurd work");
  s.s1_0 = c.number("sigma1_0"), s.s2_0 = c.number("sigma2_0");
  if (!controllers::in_domain_of_attraction(L, s.s1_0, s.s2_0))
    throw InvalidParameter(fmt::format("comparison.sigma1_0, sigma2_0 = ({}, {}): must lie in Incremona's domain of attraction S_I "
                                       "(the box (5.3) without the corners beyond (5.27))", s.s1_0, s.s2_0));
  const Node ramp = c.child("ramp");
  ramp.allow({"s2_hi_end", "t0", "t1"});
  s.ramp_s2_hi_end = ramp.number("s2_hi_end"), s.ramp_t0 = ramp.number("t0"), s.ramp_t1 = ramp.number("t1");
  if (!(s.ramp_s2_hi_end > 0 && s.ramp_s2_hi_end <= L.s2_hi))
    throw InvalidParameter("comparison.ramp.s2_hi_end", s.ramp_s2_hi_end, fmt::format("must be in (0, s2_hi = {}]", L.s2_hi), "(5.3)");
  if (!(s.ramp_t0 >= 0 && s.ramp_t1 > s.ramp_t0 && s.ramp_t1 < s.t_end))
    throw InvalidParameter("comparison.ramp.t1", s.ramp_t1, fmt::format("must satisfy 0 <= t0 = {} < t1 < t_end = {}", s.ramp_t0, s.t_end),
                           "the moving bound");
  const double rate = (L.s2_hi - s.ramp_s2_hi_end) / (s.ramp_t1 - s.ramp_t0);
  if (!(s.algorithm3.eta_dot_M >= rate && s.algorithm3.eta_m <= s.ramp_s2_hi_end - controllers::eps_c_max(s.algorithm3)))
    throw InvalidParameter(fmt::format("algorithm3: the moving bound needs eta_dot_M >= {} (its rate) and eta_m <= {} "
                                       "(its end minus eps_c); got eta_dot_M = {}, eta_m = {} ((5.37)-(5.38))",
                                       rate, s.ramp_s2_hi_end - controllers::eps_c_max(s.algorithm3), s.algorithm3.eta_dot_M,
                                       s.algorithm3.eta_m));

  const Node camp = top.child("campaign");
  camp.allow({"seed", "runs"});
  s.seed = static_cast<unsigned long long>(camp.integer("seed", 0, kMaxSeed));
  s.runs = static_cast<int>(camp.integer("runs", 1, 10000, "domain-of-attraction runs"));
  return s;
}

}  // namespace smcv::analysis
