#include "analysis/plant_study/plant_design.hpp"

#include <limits>

#include <fmt/format.h>

#include "analysis/studies/siso_csmc/campaign.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

constexpr double kInfeasible = std::numeric_limits<double>::infinity();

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
  check_minimize(o.minimize);
  const controllers::CsmcParams& base = s.loop.params;
  const GainSearchOptions so{o.budget, o.seed, o.confirm_candidates};
  DesignResult r;
  r.search = search_gains(
      kGainDims, so, o.minimize, [&](const std::vector<double>& z) { return objective(s, scaled_gains(base, z), o.minimize, nullptr); },
      [&](const std::vector<double>& z) {   // a seeded campaign of the claimed bounds, |u| within the limit
        PlantScenario c = s;
        c.loop.params = scaled_gains(base, z);
        CampaignOptions co;
        co.runs = o.confirm_runs, co.threads = 2, co.seed = o.seed, co.progress = false;
        return run_plant_campaign(m, c, c, siso_checks(c.loop), co);
      });
  r.start.params = base;
  r.start.objective = objective(s, base, o.minimize, &r.start.bounds);
  r.best.params = scaled_gains(base, r.search.best);
  r.best.objective = objective(s, r.best.params, o.minimize, &r.best.bounds);
  return r;
}

}  // namespace smcv::analysis
