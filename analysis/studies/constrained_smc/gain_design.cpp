#include "analysis/studies/constrained_smc/gain_design.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

void check_minimize(const std::string& minimize) {
  if (minimize != "tf" && minimize != "er_M")
    throw core::InvalidParameter(fmt::format("--minimize '{}': must be tf (5.121) or er_M (5.118)", minimize));
}

DesignOptions design_options(const DesignArgs& o, unsigned long long scenario_seed) {
  check_minimize(o.minimize);
  DesignOptions d;
  d.minimize = o.minimize, d.budget = o.budget.value_or(300), d.seed = o.seed.value_or(scenario_seed), d.confirm_runs = o.confirm_runs;
  if (d.budget < 1 || d.budget > 100000) throw core::InvalidParameter("--budget", d.budget, "must be in [1, 100000]", "candidates of the search");
  if (d.confirm_runs < 1 || d.confirm_runs > 10000)
    throw core::InvalidParameter("--confirm-runs", d.confirm_runs, "must be in [1, 10000]", "the confirming campaign");
  return d;
}

controllers::CsmcParams scaled_gains(const controllers::CsmcParams& base, const std::vector<double>& z) {
  if (z.size() != static_cast<std::size_t>(kGainDims)) throw std::logic_error("scaled_gains: z must have kGainDims entries");
  controllers::CsmcParams p = base;
  auto scaled = [](double v, double u) { return v * std::pow(kGainSpan, 2 * u - 1); };
  p.mu_r = scaled(base.mu_r, z[0]);
  p.mu_c = {scaled(base.mu_c[0], z[1]), scaled(base.mu_c[1], z[1])};
  p.mu_alpha = scaled(base.mu_alpha, z[2]);
  p.beta = scaled(base.beta, z[3]);
  return p;
}

namespace {

// The searched parameters only: the block's other keys stay as the user wrote them.
void write_block(YAML::Node c, const controllers::CsmcParams& p) {
  c["mu_r"] = p.mu_r;
  if (p.mu_c[0] == p.mu_c[1]) c["mu_c"] = p.mu_c[0];
  else {
    YAML::Node pair(YAML::NodeType::Sequence);
    pair.push_back(p.mu_c[0]), pair.push_back(p.mu_c[1]);
    c["mu_c"] = pair;
  }
  c["mu_alpha"] = p.mu_alpha;
  c["beta"] = p.beta;
}

bool same_gains(const controllers::CsmcParams& a, const controllers::CsmcParams& b) {
  return a.mu_r == b.mu_r && a.mu_c == b.mu_c && a.mu_alpha == b.mu_alpha && a.beta == b.beta;
}

}  // namespace

std::string scenario_with(const std::string& path, const std::vector<controllers::CsmcParams>& joints) {
  YAML::Node root = YAML::Clone(load_yaml_file(path));
  YAML::Node c = root["controller"];
  if (c.IsSequence()) {
    if (c.size() != joints.size()) throw std::logic_error("scenario_with: one controller block per joint");
    for (std::size_t j = 0; j < joints.size(); ++j) write_block(c[j], joints[j]);
  } else {
    for (const auto& p : joints)
      if (!same_gains(p, joints[0])) throw std::logic_error("scenario_with: one controller block for joints that differ");
    write_block(c, joints[0]);
  }
  root["description"] = fmt::format("{} (parameters by smcverify design)", root["description"] ? root["description"].Scalar() : "");
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string gains_text(const controllers::CsmcParams& p) {
  return fmt::format("mu_r {:.6g}, mu_c {:.6g} / {:.6g}, mu_alpha {:.6g}, beta {:.6g}", p.mu_r, p.mu_c[0], p.mu_c[1], p.mu_alpha, p.beta);
}

nlohmann::json design_json(const std::string& scenario, const DesignOptions& d, const GainSearch& r) {
  return {{"scenario", scenario}, {"minimize", d.minimize}, {"seed", d.seed}, {"evaluations", r.evaluations},
          {"feasible", r.feasible}, {"found", r.found}, {"rejected", r.rejected}, {"confirmation", r.confirmation},
          {"start_feasible", std::isfinite(r.start_objective)}};
}

std::string design_lines(const std::string& scenario, const DesignOptions& d, const GainSearch& r, double dt,
                         const std::string& start_gains, const std::string& unit) {
  std::string out = fmt::format("{}: {} candidates (seed {}), {} satisfying every hypothesis at dt = {:g} s\n", scenario, r.evaluations,
                                d.seed, r.feasible, dt);
  out += std::isfinite(r.start_objective)
             ? fmt::format("  the scenario's: {} <= {:.6g} {} ({})\n", d.minimize, r.start_objective, unit, start_gains)
             : fmt::format("  the scenario's: infeasible, a hypothesis, a tolerance or a limit fails ({})\n", start_gains);
  for (const auto& why : r.rejected) out += "  rejected: " + why + "\n";
  if (!r.found) out += "  no candidate was confirmed by its campaign: the scenario's parameters stand\n";
  return out;
}

}  // namespace smcv::analysis
