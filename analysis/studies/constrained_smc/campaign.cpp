#include "analysis/studies/constrained_smc/campaign.hpp"

#include <cmath>

#include "analysis/common/json_helpers.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

RunSetup draw_run(const Scenario& c, unsigned long long seed, int index) {
  core::Rng rng = core::make_rng(seed, static_cast<std::uint64_t>(index));
  RunSetup r;
  r.truth = c.robot;
  r.payload_kg = core::uniform(rng, c.payload_range[0], std::nextafter(c.payload_range[1], 1e300));
  r.truth.fv = core::uniform(rng, c.fv_range[0], std::nextafter(c.fv_range[1], 1e300));
  r.truth.fs = core::uniform(rng, c.fs_range[0], std::nextafter(c.fs_range[1], 1e300));
  for (int j = 0; j < 2; ++j) {
    r.q0(j) = c.waypoints[0].q(j) + core::uniform(rng, -1, 1) * c.q_halfwidth(j);
    r.qd0(j) = core::uniform(rng, -1, 1) * c.qdot_halfwidth(j);
  }
  return r;
}

namespace {

nlohmann::json run_line(int index, const RunSetup& setup, const RunResult& r) {
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : r.verdicts)
    v.push_back({{"property", x.property}, {"outcome", core::to_string(x.outcome)}, {"unit", x.unit},
                 {"margin", x.margin}, {"tolerance", x.tolerance}, {"tolerance_bound", x.tolerance_bound},
                 {"worst_ratio", ratio_json(x.worst_ratio)}});
  nlohmann::json reached = nlohmann::json::array();
  for (const auto& s : r.segments) reached.push_back(s.reached_at_s - s.start_s);
  return {{"index", index},
          {"passed", r.passed()},
          {"assumptions_hold", r.assumptions_hold},
          {"payload_kg", setup.payload_kg},
          {"fv", setup.truth.fv},
          {"fs", setup.truth.fs},
          {"q0_rad", {setup.q0(0), setup.q0(1)}},
          {"max_abs_psi_rad_s2", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"worst_constraint_margin_rad_s", r.worst_constraint_margin},
          {"reached_after_s", reached},
          {"verdicts", v}};
}

}  // namespace

nlohmann::json run_campaign(const Scenario& s, const CampaignOptions& o) {
  check_campaign_options(o);
  const Scenario c = campaign_view(s);
  const ScenarioBounds bounds = compute_bounds(c);
  core::require_all(bounds.hypotheses);
  return run_campaign(c, bounds, o);
}

nlohmann::json run_campaign(const Scenario& c, const ScenarioBounds& bounds, const CampaignOptions& o) {
  check_campaign_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const RunSetup setup = draw_run(c, o.seed, index);
    return run_line(index, setup, simulate(c, bounds, setup));
  });
  return summarize_campaign(c.name, lines, o);
}

}  // namespace smcv::analysis
