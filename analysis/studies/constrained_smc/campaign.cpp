#include "analysis/studies/constrained_smc/campaign.hpp"

#include <array>
#include <cmath>

#include "analysis/common/claims.hpp"
#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/constrained_smc/batched_simulation.hpp"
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

// Built member by member: nested initializer lists copy every value once more (a third of a batched
// campaign's time went there).
nlohmann::json run_line(int index, const RunSetup& setup, const RunResult& r) {
  nlohmann::json line = nlohmann::json::object();
  line["index"] = index;
  line["passed"] = r.passed();
  line["assumptions_hold"] = r.assumptions_hold;
  line["payload_kg"] = setup.payload_kg;
  line["fv"] = setup.truth.fv;
  line["fs"] = setup.truth.fs;
  line["q0_rad"] = std::array<double, 2>{setup.q0(0), setup.q0(1)};
  line["max_abs_psi_rad_s2"] = std::array<double, 2>{r.max_abs_psi(0), r.max_abs_psi(1)};
  line["max_abs_tau_Nm"] = std::array<double, 2>{r.max_abs_tau(0), r.max_abs_tau(1)};
  line["worst_constraint_margin_rad_s"] = r.worst_constraint_margin;
  nlohmann::json& reached = line["reached_after_s"] = nlohmann::json::array();
  for (const auto& s : r.segments) reached.push_back(s.reached_at_s - s.start_s);
  nlohmann::json& verdicts = line["verdicts"] = nlohmann::json::array();
  for (const auto& x : r.verdicts) {
    nlohmann::json& v = verdicts.emplace_back(nlohmann::json::object());
    v["property"] = x.property;
    v["outcome"] = core::to_string(x.outcome);
    v["unit"] = x.unit;
    v["margin"] = x.margin;
    v["tolerance"] = x.tolerance;
    v["tolerance_bound"] = x.tolerance_bound;
    v["worst_ratio"] = ratio_json(x.worst_ratio);
  }
  return line;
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
  std::string engine;
  const auto lines = engine_lines(
      o, batch_supports(c), [&](int index) { return draw_run(c, o.seed, index); },
      [&](const RunSetup& setup) { return simulate(c, bounds, setup); },
      [&](std::span<const RunSetup> setups) { return simulate_batch(c, bounds, setups); }, run_line, engine);
  nlohmann::json summary = summarize_campaign(c.name, lines, o);
  if (const std::string why = short_moves(c, bounds); !why.empty()) explain_unchecked(summary, why);
  summary["engine"] = engine;   // as in the manifest
  return summary;
}

}  // namespace smcv::analysis
