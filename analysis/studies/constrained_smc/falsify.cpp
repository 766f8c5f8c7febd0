#include "analysis/studies/constrained_smc/falsify.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

RunSetup setup_at(const Scenario& c, const std::vector<double>& u) {
  auto in = [](const Range& r, double x) { return r[0] + x * (r[1] - r[0]); };
  RunSetup r;
  r.truth = c.robot;
  r.payload_kg = in(c.payload_range, u[0]);
  r.truth.fv = in(c.fv_range, u[1]);
  r.truth.fs = in(c.fs_range, u[2]);
  for (int j = 0; j < 2; ++j) {
    r.q0(j) = c.waypoints[0].q(j) + (2 * u[3 + j] - 1) * c.q_halfwidth(j);
    r.qd0(j) = (2 * u[5 + j] - 1) * c.qdot_halfwidth(j);
  }
  return r;
}

core::Vec2 disturbance_headroom(const Scenario& c, const ScenarioBounds& b) {
  core::Vec2 h;
  for (int j = 0; j < 2; ++j) h(j) = std::max(0.0, c.joints[j].Psi_M - b.psi.upper[j]);
  return h;
}

RunSetup search_setup_at(const Scenario& c, const ScenarioBounds& b, const std::vector<double>& u) {
  RunSetup r = setup_at(c, u);
  double horizon = 0;
  for (const auto& seg : b.segments) horizon += std::min(c.max_segment_s, seg.tf_max() + c.hold_s);
  const core::Vec2 h = disturbance_headroom(c, b);
  r.disturbance_hold_s = horizon / kDisturbanceLevels;
  for (int k = 0; k < kDisturbanceLevels; ++k)
    r.disturbance.emplace_back((2 * u[kBoxDimensions + 2 * k] - 1) * h(0), (2 * u[kBoxDimensions + 2 * k + 1] - 1) * h(1));
  return r;
}

Robustness run_robustness(const RunResult& r) { return robustness_of(r.verdicts, r.assumptions_hold); }

Falsification falsify(const ScenarioBounds& bounds, const Scenario& simulated, const SearchOptions& so) {
  const Scenario sim = campaign_view(simulated);
  core::require_all(bounds.hypotheses);
  Falsification f;
  f.algorithm = so.algorithm;
  f.search = minimize_robustness(kSearchDimensions, [&](const std::vector<double>& u) {
    return run_robustness(simulate(sim, bounds, search_setup_at(sim, bounds, u)));
  }, so);
  // Monte Carlo: the campaign's own draws, as many runs.
  f.monte_carlo = sample_robustness([&](int k) { return run_robustness(simulate(sim, bounds, draw_run(sim, so.seed, k))); }, so);
  return f;
}

nlohmann::json falsification_json(const Scenario& c, const ScenarioBounds& b, const Falsification& f) {
  auto with_point = [&](const SearchResult& s) {
    nlohmann::json j = search_json(s);
    const RunSetup r = search_setup_at(campaign_view(c), b, s.at);
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& d : r.disturbance) levels.push_back({d(0), d(1)});
    j["parameters"] = {{"payload_kg", r.payload_kg}, {"fv", r.truth.fv}, {"fs", r.truth.fs},
                       {"q0_rad", {r.q0(0), r.q0(1)}}, {"qd0_rad_s", {r.qd0(0), r.qd0(1)}},
                       {"disturbance_rad_s2", levels}, {"disturbance_hold_s", r.disturbance_hold_s}};
    return j;
  };
  nlohmann::json j = with_point(f.search);
  j["algorithm"] = f.algorithm;
  j["scenario"] = c.name;
  j["monte_carlo"] = search_json(f.monte_carlo);
  j["monte_carlo_worst_robustness"] = j["monte_carlo"]["worst_robustness"];
  j["robustness"] = "min over the run's verdicts of margin / the smallest value of the bound it checks (< 0: exceeded)";
  const core::Vec2 h = disturbance_headroom(campaign_view(c), b);
  j["parameterization"] = fmt::format("the campaign box and an additive joint acceleration, {} levels per joint within "
                                      "+-({:.4g}, {:.4g}) rad/s^2 = Psi_M - the certified sup |Psi_j| (5.156); random runs: "
                                      "the campaign's draws, no disturbance", kDisturbanceLevels, h(0), h(1));
  return j;
}

}  // namespace smcv::analysis
