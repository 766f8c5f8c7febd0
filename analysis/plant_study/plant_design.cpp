#include "analysis/plant_study/plant_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>
#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

constexpr double kSpan = 4;   // each parameter within [value / kSpan, value kSpan]
constexpr double kInfeasible = std::numeric_limits<double>::infinity();

controllers::CsmcParams candidate(const controllers::CsmcParams& base, const std::vector<double>& z) {
  controllers::CsmcParams p = base;
  auto scaled = [&](double v, double u) { return v * std::pow(kSpan, 2 * u - 1); };   // u in [0, 1]
  p.mu_r = scaled(base.mu_r, z[0]);
  p.mu_c = {scaled(base.mu_c[0], z[1]), scaled(base.mu_c[1], z[1])};
  p.mu_alpha = scaled(base.mu_alpha, z[2]);
  p.beta = scaled(base.beta, z[3]);
  return p;
}

// The certified objective of `p`, or +inf when a check fails (the calculators decide every candidate).
double objective(const PlantScenario& s, const controllers::CsmcParams& p, const std::string& minimize, proofs_check::JointBounds* out) {
  for (const auto& h : controllers::check(p))
    if (!h.holds) return kInfeasible;
  SisoScenario l = s.loop;
  l.params = p;
  const SisoChecks c = siso_checks(l);
  if (!core::all_hold(c.bounds.hypotheses) || !c.bounds.in_domain_of_attraction) return kInfeasible;
  if (!c.constraint.meaningful() || !c.sigma_domain.meaningful() || !c.er.meaningful()) return kInfeasible;
  if (static_cast<double>(l.steps) * l.dt < c.bounds.tf.hi) return kInfeasible;
  if (out) *out = c.bounds;
  return minimize == "tf" ? c.bounds.tf.hi : c.bounds.er_M.hi;
}

}  // namespace

DesignResult design_plant(const PlantModel& m, const PlantScenario& s, const DesignOptions& o) {
  if (s.relay) throw core::InvalidParameter(fmt::format("{}: design searches Algorithms 2-3's parameters; the scenario gives the relay",
                                                        s.loop.name));
  if (o.minimize != "tf" && o.minimize != "er_M")
    throw core::InvalidParameter(fmt::format("--minimize '{}': must be tf (5.121) or er_M (5.118)", o.minimize));
  if (o.budget < 1 || o.budget > 100000)
    throw core::InvalidParameter("--budget", o.budget, "must be in [1, 100000]", "candidates of the search");
  DesignResult r;
  r.start.params = s.loop.params;
  r.start.objective = objective(s, s.loop.params, o.minimize, &r.start.bounds);
  struct Seen {
    double value;
    std::vector<double> z;
  };
  std::vector<Seen> feasible;
  auto eval = [&](const std::vector<double>& z) {
    ++r.evaluations;
    const double v = objective(s, candidate(s.loop.params, z), o.minimize, nullptr);
    if (std::isfinite(v)) feasible.push_back({v, z});
    return v;
  };
  nlopt::srand(o.seed);
  nlopt::opt opt(nlopt::GN_ESCH, 4);
  opt.set_lower_bounds(std::vector<double>(4, 0.0));
  opt.set_upper_bounds(std::vector<double>(4, 1.0));
  opt.set_maxeval(static_cast<unsigned>(std::max(1, o.budget - 1)));
  opt.set_min_objective(
      [](unsigned n, const double* x, double*, void* data) {
        auto& f = *static_cast<decltype(eval)*>(data);
        const double v = f(std::vector<double>(x, x + n));
        return std::isfinite(v) ? v : 1e300;   // NLopt takes no infinity; an infeasible candidate is never chosen
      },
      &eval);
  std::vector<double> z(4, 0.5);   // the scenario's own point first
  eval(z);
  double best = 0;
  try {
    opt.optimize(z, best);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::runtime_error&) {   // NLopt's failure: the candidates seen so far stand
  }
  r.feasible = static_cast<int>(feasible.size());
  std::sort(feasible.begin(), feasible.end(), [](const Seen& a, const Seen& b) { return a.value < b.value; });
  // Confirm the best candidates in order: a seeded campaign of the claimed bounds, |u| within the limit.
  r.best = r.start;
  int tried = 0;
  double last = -1;
  for (const auto& f : feasible) {
    if (tried >= o.confirm_candidates) break;
    if (f.value == last) continue;   // the same candidate evaluated twice
    last = f.value;
    ++tried;
    PlantScenario c = s;
    c.loop.params = candidate(s.loop.params, f.z);
    const SisoChecks checks = siso_checks(c.loop);
    CampaignOptions co;
    co.runs = o.confirm_runs, co.threads = 2, co.seed = o.seed, co.progress = false;
    nlohmann::json summary = run_plant_campaign(m, c, c, checks, co);
    r.confirmation = summary;
    if (summary["passed"].get<bool>()) {
      r.best = {c.loop.params, f.value, checks.bounds};
      r.found = true;
      break;
    }
    r.rejected.push_back(fmt::format("{} = {:.6g}: its campaign failed ({} of {} runs passed, {} assumption violations)", o.minimize,
                                     f.value, summary["runs_passed"].get<int>(), o.confirm_runs,
                                     summary["assumption_violations"].get<int>()));
  }
  return r;
}

std::string scenario_with(const std::string& path, const controllers::CsmcParams& p) {
  YAML::Node root = YAML::Clone(load_yaml_file(path));
  YAML::Node c = root["controller"];
  for (const auto& [name, member] : controllers::kCsmcFields) c[name] = p.*member;
  for (const auto& [name, member] : controllers::kCsmcConstraintFields) {
    const auto& v = p.*member;
    if (v[0] == v[1]) c[name] = v[0];
    else {
      YAML::Node pair(YAML::NodeType::Sequence);
      pair.push_back(v[0]), pair.push_back(v[1]);
      c[name] = pair;
    }
  }
  root["description"] = fmt::format("{} (parameters by smcverify design)", root["description"] ? root["description"].Scalar() : "");
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace smcv::analysis
