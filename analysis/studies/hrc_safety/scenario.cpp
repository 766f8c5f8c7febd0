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

using namespace schema;

const Section& contour_section() {
  static const Section s{"the contour graph: the velocity bound as the distance to the obstacle falls", {
      number("l_high_deg_s", "deg/s", "the bound far from the obstacle", "(5.198)").above(0),
      number("l_low_deg_s", "deg/s", "the bound at the stop zone", "(5.198)").above(0).rule("<= l_high_deg_s"),
      number("m", "1/s", "slope of the bound in the distance", "(5.198)").above(0)}};
  return s;
}

const Section& leg_section() {
  static const Section s{"one straight leg of the obstacle's scripted path, then a dwell", {
      number("x_m", "m", "x of the leg's end", "Algorithm 4"),
      number("y_m", "m", "y of the leg's end", "Algorithm 4"),
      number("speed_m_s", "m/s", "the obstacle's speed along the leg", "(5.196)").above(0).rule("<= obstacle.v_max_m_s"),
      number("dwell_s", "s", "time the obstacle stays at the leg's end", "Algorithm 4").at_least(0).optional(0)}};
  return s;
}

const Section& obstacle_section() {
  static const Section s{"the obstacle (a person) approaching the robot", {
      number("radius_m", "m", "the obstacle's radius r_o", "(5.194)").above(0),
      number("v_max_m_s", "m/s", "the obstacle's largest speed v_oc,M; m v_oc,M < eta_dot_M", "(5.196), (5.220)").above(0),
      numbers("start_m", 2, 2, "m", "the obstacle's start, outside the stop zone at the first waypoint", "Algorithm 4")
          .of("x, y"),
      section_list("path", leg_section(), 1, 1000, "the nominal run's scripted path")}};
  return s;
}

const Section& safety_section() {
  static const Section s{"the human-robot safety concept of Section 5.2", {
      section("contour_graph", contour_section(), "the bound (5.198)"),
      number("b_m", "m", "the stop zone's size b; must satisfy (5.228) (else exit 2, or --allow-unsafe)", "(5.197)").above(0),
      section("obstacle", obstacle_section(), "the obstacle"),
      choice_list("campaign_paths", {"pursuit", "random_waypoints", "along_link", "scripted"}, 1, 4,
                  "the obstacle paths the campaign cycles through per run", "Algorithm 4")
          .optional("all four"),
      number("max_time_s", "s", "a run ends here at the latest", "simulation").above(0).optional(60),
      number("negative_control_b_m", "m", "the report's undersized stop zone (0: none)", "(5.228)").at_least(0).optional(0)}};
  return s;
}

SafetySpec read_safety(const Reader& n) {
  SafetySpec f;
  const Reader g = n.child("contour_graph");
  f.contour.l_high = core::deg2rad(g.number("l_high_deg_s"));
  f.contour.l_low = core::deg2rad(g.number("l_low_deg_s"));
  f.contour.m = g.number("m");
  if (!(f.contour.l_low <= f.contour.l_high))
    g.fail("l_low_deg_s", g.number("l_low_deg_s"), fmt::format("be <= l_high_deg_s = {}", g.number("l_high_deg_s")));
  g.done();
  f.b = n.number("b_m");
  f.max_time_s = n.number("max_time_s");
  f.negative_control_b = n.number("negative_control_b_m");

  const Reader o = n.child("obstacle");
  f.ro = o.number("radius_m");
  f.v_max = o.number("v_max_m_s");
  const auto start = o.pair("start_m");
  f.obstacle_start = core::Vec2(start[0], start[1]);
  for (const Reader& leg : o.items("path")) {
    ObstacleLeg l{{leg.number("x_m"), leg.number("y_m")}, leg.number("speed_m_s"), leg.number("dwell_s")};
    if (!(l.speed <= f.v_max)) leg.fail("speed_m_s", l.speed, fmt::format("be <= obstacle.v_max_m_s = {}", f.v_max));
    f.path.push_back(l);
    leg.done();
  }
  o.done();
  f.campaign_paths = {"pursuit", "random_waypoints", "along_link", "scripted"};
  if (n.has("campaign_paths")) f.campaign_paths = n.choice_list("campaign_paths");
  n.done();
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

const schema::Section& hrc_safety_schema() {
  static const schema::Section s = [] {
    auto fields = robot_task_fields();
    fields.push_back(schema::section("safety", safety_section(), "the safety concept: its bound is the contour graph (5.198)"));
    return schema::top_level("hrc_safety", "Section 5.2: the human-robot safety concept on the two-link robot, "
                             "Algorithm 3 under the contour graph (5.198) with the stop zone of Algorithm 4", std::move(fields));
  }();
  return s;
}

SafetyScenario load_safety_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root.IsMap() && root["constraints"])
    throw InvalidParameter("constraints: a safety scenario takes its bounds from safety.contour_graph (5.198)");
  const schema::Reader top = schema::open_scenario(root, path, "hrc_safety", hrc_safety_schema());
  SafetyScenario s;
  s.task = read_robot_task(top);
  s.safety = read_safety(top.child("safety"));
  top.done();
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
