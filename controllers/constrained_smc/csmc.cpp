#include "controllers/constrained_smc/csmc.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "controllers/constrained_smc/csmc_laws.hpp"

namespace smcv::controllers {

namespace {
core::Hypothesis rule(const std::string& id, const std::string& eq, bool holds,
                      const std::string& detail) {
  return {id, eq, holds, detail};
}
}  // namespace

std::vector<core::Hypothesis> check(const CsmcParams& p) {
  std::vector<core::Hypothesis> h;
  for (const auto& [name, member] : kCsmcFields)
    h.push_back(rule(std::string(name) + " finite", "(5.34)-(5.57)", std::isfinite(p.*member),
                     fmt::format("{} = {}, must be finite", name, p.*member)));
  for (const auto& [name, member] : kCsmcConstraintFields)
    for (int i = 0; i < 2; ++i)
      h.push_back(rule(fmt::format("{}{} finite", name, i + 1), "(5.49), (5.57)", std::isfinite((p.*member)[i]),
                       fmt::format("{}{} = {}, must be finite", name, i + 1, (p.*member)[i])));
  h.push_back(rule("er_floor finite", "singular |er|^(gamma-1)", std::isfinite(p.er_floor),
                   fmt::format("er_floor = {}, must be finite", p.er_floor)));
  auto positive = [&](const char* name, double v, const char* eq) {
    h.push_back(rule(std::string(name) + " > 0", eq, v > 0, fmt::format("{} = {}, must be > 0", name, v)));
  };
  positive("mu_r", p.mu_r, "(5.44)");
  positive("mu_c1", p.mu_c[0], "(5.49)");
  positive("mu_c2", p.mu_c[1], "(5.49)");
  positive("mu_alpha", p.mu_alpha, "(5.41)");
  positive("beta", p.beta, "(5.39)");
  positive("eps_r", p.eps_r, "(5.56)");
  positive("eps_c1", p.eps_c[0], "(5.57)");
  positive("eps_c2", p.eps_c[1], "(5.57)");
  positive("eta_m", p.eta_m, "(5.37)");
  positive("eta_dot_M", p.eta_dot_M, "(5.38)");
  positive("Gamma_m", p.Gamma_m, "(5.34)");
  positive("er_floor", p.er_floor, "singular |er|^(gamma-1)");
  h.push_back(rule("0 < gamma < 1", "(5.39)", p.gamma > 0 && p.gamma < 1,
                   fmt::format("gamma = {}, must lie in (0, 1)", p.gamma)));
  h.push_back(rule("Psi_M >= 0", "(5.34)", p.Psi_M >= 0,
                   fmt::format("Psi_M = {}, must be >= 0", p.Psi_M)));
  h.push_back(rule("Gamma_m <= Gamma_M", "(5.34)", p.Gamma_m <= p.Gamma_M,
                   fmt::format("Gamma_m = {} > Gamma_M = {}", p.Gamma_m, p.Gamma_M)));
  for (int i = 0; i < 2; ++i)
    h.push_back(rule(fmt::format("mu_c{} >= mu_r", i + 1), "Theorem 12, (5.95)", p.mu_c[i] >= p.mu_r,
                     fmt::format("mu_c{} = {} < mu_r = {}", i + 1, p.mu_c[i], p.mu_r)));
  return h;
}

Csmc::Csmc(const CsmcParams& params, CsmcVariant variant)
    : params_(params), variant_(variant), alpha_(alpha(params)) {
  core::require_all(check(params));
}

double Csmc::step(const CsmcInput& in) {
  const CsmcStep<double> out =
      constrained_law(params_, alpha_, variant_ == CsmcVariant::kIdeal, in.er, in.ydot, in.eta, in.eta_dot);
  state_.sigma_r = out.sigma_r;
  state_.sigma_c = out.sigma_c;
  // Branch selection of Algorithms 2 and 3: s_ci y' > eta_ci  <=>  sigma_ci > 0, the last one listed wins.
  state_.branch = out.sigma_c[1] > 0.0   ? CsmcBranch::kConstraint2
                  : out.sigma_c[0] > 0.0 ? CsmcBranch::kConstraint1
                                         : CsmcBranch::kTracking;
  state_.u = out.u;
  return out.u;
}

}  // namespace smcv::controllers
