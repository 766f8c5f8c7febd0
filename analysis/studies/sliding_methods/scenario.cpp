#include "analysis/studies/sliding_methods/scenario.hpp"

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

SlidingMethodsScenario load_sliding_methods_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "sliding_methods");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "campaign", "terminal", "super_twisting"});
  SlidingMethodsScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  const Node c = top.child("campaign");
  c.allow({"seed", "runs"});
  s.seed = static_cast<unsigned long long>(c.integer("seed", 0, kMaxSeed));
  s.runs = static_cast<int>(c.integer("runs", 1, 10000, "runs per method"));
  const Node tm = top.child("terminal");
  tm.allow({"ftsm_gamma", "chain_gamma0", "chain_gamma1"});
  auto exponents = [&](const char* key, double lo, const char* rule, const char* eq) {
    const Range r = tm.range(key);
    if (!(r[0] > lo && r[1] < 1))
      throw core::InvalidParameter(fmt::format("terminal.{} = [{}, {}]: must lie inside {} ({})", key, r[0], r[1], rule, eq));
    return r;
  };
  s.terminal.ftsm_gamma = exponents("ftsm_gamma", 0, "(0, 1)", "(2.138)");
  s.terminal.chain_gamma0 = exponents("chain_gamma0", 2.0 / 3, "((r - 1) / r, 1) = (2/3, 1) for r = 3", "(2.144)");
  s.terminal.chain_gamma1 = exponents("chain_gamma1", 0.5, "((r - 2) / (r - 1), 1) = (1/2, 1) for r = 3", "(2.144)");
  const Node st = top.child("super_twisting");
  st.allow({"lambda", "alpha", "gamma_m", "gamma_M", "psi_dot_M"});
  auto& f = s.super_twisting;
  f.params = {st.number("lambda"), st.number("alpha"), numerics::Discretization::explicit_euler};
  f.bounds = {st.number("gamma_m"), st.number("gamma_M"), st.number("psi_dot_M")};
  if (!(f.params.lambda > 0)) throw core::InvalidParameter("super_twisting.lambda", f.params.lambda, "must be > 0", "(2.133)");
  if (!(f.params.alpha > 0)) throw core::InvalidParameter("super_twisting.alpha", f.params.alpha, "must be > 0", "(2.134)");
  if (!(f.bounds.gamma_m > 0)) throw core::InvalidParameter("super_twisting.gamma_m", f.bounds.gamma_m, "must be > 0", "(2.132)");
  if (!(f.bounds.gamma_M >= f.bounds.gamma_m))
    throw core::InvalidParameter("super_twisting.gamma_M", f.bounds.gamma_M, "must be >= super_twisting.gamma_m", "(2.132)");
  if (!(f.bounds.psi_dot_M >= 0))
    throw core::InvalidParameter("super_twisting.psi_dot_M", f.bounds.psi_dot_M, "must be >= 0 (the bound on |Psi'|)", "(2.132)");
  auto cert = controllers::certify_super_twisting(f.params, f.bounds);
  cert.hypothesis.remedy = "raise super_twisting.alpha above super_twisting.psi_dot_M / super_twisting.gamma_m, and super_twisting.lambda with it";
  core::require_all({cert.hypothesis});
  return s;
}

}  // namespace smcv::analysis
