#include "analysis/studies/hrc_safety/campaign.hpp"

#include <algorithm>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/hrc_safety/safety_batched.hpp"
#include "analysis/studies/hrc_safety/results_json.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

SafetyRunSetup draw_safety_run(const SafetyScenario& c, unsigned long long seed, int index) {
  const RunSetup base = draw_run(c.task, seed, index);
  const auto& kinds = c.safety.campaign_paths;
  core::Rng rng = core::make_rng(core::mix_seed(seed, 0x5afe), static_cast<std::uint64_t>(index));
  const auto links = controllers::robot_links(c.task.robot.d1, c.task.robot.d2, base.q0);
  return {base.truth, base.payload_kg, base.q0, base.qd0,
          random_plan(c.safety, safety_graph(c).disk_radius, kinds[static_cast<std::size_t>(index) % kinds.size()], links, rng)};
}

nlohmann::json run_safety_campaign(const SafetyScenario& c, const SafetyScenarioBounds& bounds,
                                   const CampaignOptions& o) {
  check_campaign_options(o);
  auto line_of = [](int index, const SafetyRunSetup& setup, const SafetyRunResult& r) {
    nlohmann::json line = safety_run_json(r);
    line["index"] = index;
    line["obstacle"] = setup.obstacle.kind;
    line["payload_kg"] = setup.payload_kg;
    line["fv"] = setup.truth.fv;
    line["fs"] = setup.truth.fs;
    line.erase("stop_zone_events");
    return line;
  };
  CampaignOptions keyed = o;   // the keys its summary reads back from each line
  keyed.line_keys = {{"obstacle", nlohmann::json::value_t::string},
                     {"collided", nlohmann::json::value_t::boolean},
                     {"worst_collision_speed_m_s", nlohmann::json::value_t::number_float}};
  std::string engine;
  const auto lines = engine_lines(
      keyed, batch_supports(c.task), [&](int index) { return draw_safety_run(c, o.seed, index); },
      [&](const SafetyRunSetup& setup) { return simulate_safety(c, bounds, setup); },
      [&](std::span<const SafetyRunSetup> setups) { return simulate_safety_batch(c, bounds, setups); }, line_of, engine);
  nlohmann::json summary = summarize_campaign(c.task.name, lines, o);
  int collisions = 0, above = 0;
  double worst_speed = 0;
  nlohmann::json by_kind = nlohmann::json::object();
  const double bound = bounds.theorem.v_collision.hi;
  for (const auto& [index, j] : lines) {
    const std::string kind = j["obstacle"];
    const bool hit = j["collided"].get<bool>();
    const double v = j["worst_collision_speed_m_s"];
    collisions += hit;
    above += hit && v > bound;
    worst_speed = std::max(worst_speed, v);
    auto& k = by_kind[kind];
    if (k.is_null()) k = {{"runs", 0}, {"runs_passed", 0}, {"collisions", 0}, {"worst_collision_speed_m_s", 0.0}};
    k["runs"] = k["runs"].get<int>() + 1;
    k["runs_passed"] = k["runs_passed"].get<int>() + j["passed"].get<bool>();
    k["collisions"] = k["collisions"].get<int>() + hit;
    k["worst_collision_speed_m_s"] = std::max(k["worst_collision_speed_m_s"].get<double>(), v);
  }
  summary["collisions"] = collisions;
  summary["collisions_above_bound"] = above;
  summary["worst_collision_speed_m_s"] = worst_speed;
  summary["v_collision_bound_m_s"] = bound;
  summary["b_m"] = c.safety.b;
  summary["b_sufficient"] = bounds.theorem.b_sufficient;
  summary["by_obstacle"] = by_kind;
  summary["engine"] = engine;   // as in the manifest
  return summary;
}

}  // namespace smcv::analysis
