#include "analysis/studies/hrc_safety/falsify.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/constrained_smc/falsify.hpp"
#include "analysis/studies/hrc_safety/campaign.hpp"

namespace smcv::analysis {

int safety_dimensions() { return kBoxDimensions + 5; }

SafetyRunSetup safety_setup_at(const SafetyScenario& c, const std::vector<double>& u) {
  const std::vector<double> robot(u.begin(), u.begin() + kBoxDimensions);
  const RunSetup base = setup_at(c.task, robot);
  const double* o = u.data() + kBoxDimensions;
  auto polar = [](double r, double a) { return core::Vec2(r * std::cos(a), r * std::sin(a)); };
  const double D = safety_graph(c).disk_radius, v = c.safety.v_max;
  ObstaclePlan plan;
  plan.kind = "pursuit (searched)";
  plan.start = polar(D + 0.3, 2 * std::numbers::pi * o[0]);
  plan.legs.push_back({LegKind::kDwell, core::Vec2::Zero(), 2, 0, 3 * o[1]});
  plan.legs.push_back({LegKind::kPursue, core::Vec2::Zero(), 2, v * (0.5 + 0.5 * o[3]), 2 + 4 * o[2]});
  plan.legs.push_back({LegKind::kGoTo, polar(D + 2.0, 2 * std::numbers::pi * o[4]), 2, v, 0});
  return {base.truth, base.payload_kg, base.q0, base.qd0, plan};
}

namespace {

// (5.264) compares the exact fastest point speed with max_j |q_j'| (d1 + 2 d2): equal while the robot
// rests, so every run (q'(t0) = 0 included) has margin 0 there and the claim cannot rank runs. The
// search leaves it out; the campaign still checks it.
std::vector<core::Verdict> ranked(const std::vector<core::Verdict>& verdicts) {
  std::vector<core::Verdict> out;
  for (const auto& v : verdicts)
    if (v.property.find("(5.264)") == std::string::npos) out.push_back(v);
  return out;
}

}  // namespace

Robustness safety_robustness(const SafetyRunResult& r, bool negative_control) {
  const std::vector<core::Verdict> verdicts = ranked(r.verdicts);
  if (!negative_control) return robustness_of(verdicts, r.assumptions_hold);
  const nlohmann::json worst = worst_robustness(verdicts_json(verdicts), true);
  if (worst.is_null()) return {std::numeric_limits<double>::infinity(), "", false};
  bool violated = false;
  for (const auto& v : verdicts) violated |= v.outcome != core::Outcome::kNotApplicable && v.margin + v.tolerance < 0;
  return {worst["value"].get<double>(), worst["property"].get<std::string>(), violated};
}

SafetyFalsification falsify_safety(const SafetyScenarioBounds& bounds, const SafetyScenario& c, const SearchOptions& o,
                                   bool negative_control) {
  SafetyFalsification f;
  f.algorithm = o.algorithm;
  f.negative_control = negative_control;
  f.search = minimize_robustness(safety_dimensions(), [&](const std::vector<double>& u) {
    return safety_robustness(simulate_safety(c, bounds, safety_setup_at(c, u)), negative_control);
  }, o);
  f.monte_carlo = sample_robustness([&](int k) {
    return safety_robustness(simulate_safety(c, bounds, draw_safety_run(c, o.seed, k)), negative_control);
  }, o);
  return f;
}

nlohmann::json safety_falsification_json(const SafetyScenario& c, const SafetyFalsification& f) {
  nlohmann::json j = search_json(f.search);
  const SafetyRunSetup at = safety_setup_at(c, f.search.at);
  const auto& legs = at.obstacle.legs;
  j["parameters"] = {{"payload_kg", at.payload_kg}, {"fv", at.truth.fv}, {"fs", at.truth.fs},
                     {"q0_rad", {at.q0(0), at.q0(1)}}, {"qd0_rad_s", {at.qd0(0), at.qd0(1)}},
                     {"obstacle_start_m", {at.obstacle.start(0), at.obstacle.start(1)}}, {"dwell_s", legs[0].duration_s},
                     {"pursuit_s", legs[1].duration_s}, {"pursuit_speed_m_s", legs[1].speed}};
  j["algorithm"] = f.algorithm;
  j["parameterization"] = "the campaign box and an obstacle pursuing the robot (start angle, dwell, pursuit time and speed, exit)";
  j["scenario"] = c.task.name;
  j["b_m"] = c.safety.b;
  j["negative_control"] = f.negative_control;
  j["monte_carlo"] = search_json(f.monte_carlo);
  j["monte_carlo_worst_robustness"] = j["monte_carlo"]["worst_robustness"];
  j["robustness"] = f.negative_control
                        ? "stop zone below (5.228): min over every verdict but (5.264) of margin / bound as if Theorem 20 applied (< 0: exceeded)"
                        : "min over the run's verdicts but (5.264) (met with equality at rest) of margin / the smallest value of the bound "
                          "it checks (< 0: exceeded)";
  return j;
}

}  // namespace smcv::analysis
