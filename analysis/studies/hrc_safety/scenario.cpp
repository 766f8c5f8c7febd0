#include "analysis/studies/hrc_safety/scenario.hpp"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/scenario_file.hpp"
#include "controllers/safety/safety_geometry.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

SafetySpec read_safety(const Node& n) {
  n.allow({"contour_graph", "b_m", "obstacle", "campaign_paths", "max_time_s", "negative_control_b_m"});
  SafetySpec f;
  const Node g = n.child("contour_graph");
  g.allow({"l_high_deg_s", "l_low_deg_s", "m"});
  f.contour.l_high = core::deg2rad(g.number("l_high_deg_s"));
  f.contour.l_low = core::deg2rad(g.number("l_low_deg_s"));
  f.contour.m = g.number("m");
  require_positive("safety.contour_graph.l_high_deg_s", g.number("l_high_deg_s"), "(5.198)");
  require_positive("safety.contour_graph.l_low_deg_s", g.number("l_low_deg_s"), "(5.198)");
  require_positive("safety.contour_graph.m", f.contour.m, "(5.198)");
  if (!(f.contour.l_low <= f.contour.l_high))
    throw InvalidParameter("safety.contour_graph.l_low_deg_s", g.number("l_low_deg_s"),
                           "must be <= l_high_deg_s", "(5.198)");
  f.b = n.number("b_m");
  require_positive("safety.b_m", f.b, "(5.197)");
  f.max_time_s = n.number_or("max_time_s", f.max_time_s);
  f.negative_control_b = n.number_or("negative_control_b_m", 0);
  require_non_negative("safety.negative_control_b_m", f.negative_control_b);
  require_positive("safety.max_time_s", f.max_time_s, "simulation");

  const Node o = n.child("obstacle");
  o.allow({"radius_m", "v_max_m_s", "start_m", "path"});
  f.ro = o.number("radius_m");
  require_positive("safety.obstacle.radius_m", f.ro, "(5.194)");
  f.v_max = o.number("v_max_m_s");
  require_positive("safety.obstacle.v_max_m_s", f.v_max, "(5.196)");
  const auto start = o.pair("start_m");
  f.obstacle_start = core::Vec2(start[0], start[1]);
  const Node path = o.child("path");
  if (!path.raw().IsSequence() || path.raw().size() < 1)
    throw InvalidParameter("safety.obstacle.path: must list at least one leg");
  for (std::size_t i = 0; i < path.raw().size(); ++i) {
    const std::string at = fmt::format("safety.obstacle.path[{}]", i);
    const Node leg(path.raw()[i], at);
    leg.allow({"x_m", "y_m", "speed_m_s", "dwell_s"});
    ObstacleLeg l{{leg.number("x_m"), leg.number("y_m")}, leg.number("speed_m_s"), leg.number_or("dwell_s", 0)};
    if (!(l.speed > 0 && l.speed <= f.v_max))
      throw InvalidParameter(at + ".speed_m_s", l.speed,
                             fmt::format("must lie in (0, v_max_m_s = {}]", f.v_max), "(5.196)");
    require_non_negative(at + ".dwell_s", l.dwell_s);
    f.path.push_back(l);
  }
  f.campaign_paths = {"pursuit", "random_waypoints", "along_link", "scripted"};
  if (n.has("campaign_paths")) {
    f.campaign_paths.clear();
    const Node kinds = n.child("campaign_paths");
    if (!kinds.raw().IsSequence() || kinds.raw().size() < 1)
      throw InvalidParameter("safety.campaign_paths: must list at least one path kind");
    for (std::size_t i = 0; i < kinds.raw().size(); ++i) {
      const auto kind = scalar_text(kinds.raw()[i], fmt::format("safety.campaign_paths[{}]", i));
      if (kind != "pursuit" && kind != "random_waypoints" && kind != "along_link" && kind != "scripted")
        throw InvalidParameter(fmt::format(
            "safety.campaign_paths: '{}' must be one of pursuit, random_waypoints, along_link, scripted", kind));
      f.campaign_paths.push_back(kind);
    }
  }
  return f;
}

// Algorithm 4 assumes p_oc(t0) outside S.
void check_obstacle_start(const SafetyScenario& s) {
  const auto links = controllers::robot_links(s.task.robot.d1, s.task.robot.d2, s.task.waypoints[0].q);
  const double d = controllers::distance_to_robot(links, s.safety.obstacle_start);
  if (!(d > s.safety.b))
    throw InvalidParameter("safety.obstacle.start_m", d,
                           fmt::format("distance to the robot at {} must exceed b = {} m: p_oc(t0) "
                                       "must lie outside the stop zone", s.task.waypoints[0].name, s.safety.b),
                           "Algorithm 4");
}

}  // namespace

controllers::ContourGraph safety_graph(const SafetyScenario& s) {
  return controllers::contour_graph(s.safety.contour, s.task.robot.d1, s.task.robot.d2, s.safety.b);
}

SafetyScenario with_stop_zone_size(SafetyScenario s, double b) {
  require_positive("--b-m", b, "(5.197)");
  s.safety.b = b;
  check_obstacle_start(s);
  return s;
}

SafetyScenario load_safety_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "hrc_safety");
  const Node top(root, "");
  if (top.has("constraints"))
    throw InvalidParameter("constraints: a safety scenario takes its bounds from safety.contour_graph (5.198)");
  std::set<std::string> keys = robot_task_keys();
  keys.insert("safety");
  top.allow(keys);
  SafetyScenario s;
  s.task = read_robot_task(top);
  s.safety = read_safety(top.child("safety"));
  check_obstacle_start(s);
  return s;
}

double safety_steps_per_run(const SafetyScenario& s) { return std::ceil(s.safety.max_time_s / s.task.dt); }

SafetyScenario campaign_view(const SafetyScenario& s) {
  SafetyScenario c = s;
  c.task = campaign_view(s.task);   // the robot task's view
  return c;
}

}  // namespace smcv::analysis
