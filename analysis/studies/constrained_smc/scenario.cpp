#include "analysis/studies/constrained_smc/scenario.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

void read_constraints(const Node& c, Scenario& s) {
  c.allow({"a_c", "b_c_deg_s", "c_c_deg_s"});
  s.bound.a_c = c.number("a_c");
  s.bound.b_c = core::deg2rad(c.number("b_c_deg_s"));
  s.bound.c_c = core::deg2rad(c.number("c_c_deg_s"));
  require_non_negative("constraints.a_c", s.bound.a_c);
  if (!(s.bound.b_c > 0))
    throw InvalidParameter("constraints.b_c_deg_s", c.number("b_c_deg_s"), "must be > 0", "(5.151)");
  if (!(s.bound.b_c <= s.bound.c_c))
    throw InvalidParameter("constraints.c_c_deg_s", c.number("c_c_deg_s"), "must be >= b_c", "(5.151)");
}

}  // namespace

std::pair<controllers::CsmcParams, double> read_controller(const Node& n) {
  std::set<std::string> keys = {"mu_e_fraction"};
  for (const auto& field : controllers::kCsmcFields) keys.insert(field.first);
  for (const auto& field : controllers::kCsmcConstraintFields) keys.insert(field.first);
  n.allow(keys);
  controllers::CsmcParams p;
  for (const auto& [name, member] : controllers::kCsmcFields) p.*member = n.number(name);
  for (const auto& [name, member] : controllers::kCsmcConstraintFields) p.*member = n.per_constraint(name);
  // Structural rules are checked here so that the message names the scenario field.
  for (const auto& h : controllers::check(p))
    if (!h.holds) throw InvalidParameter(fmt::format("{}: {} ({})", n.path(), h.detail, h.equation));
  const double fraction = n.number("mu_e_fraction");
  if (!(fraction > 0 && fraction <= 1))
    throw InvalidParameter(n.path() + ".mu_e_fraction", fraction,
                           "must lie in (0, 1] so that 0 < mu_e <= eta_m sqrt2", "(5.102)");
  return {p, fraction};
}

const std::set<std::string>& robot_task_keys() {
  static const std::set<std::string> keys = {"kind", "format_version", "name", "description", "robot", "waypoints",
                                             "payload", "controller", "initial", "simulation", "campaign", "thesis"};
  return keys;
}

Scenario read_robot_task(const Node& top) {
  Scenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");

  if (top.has("robot")) {
    const Node r = top.child("robot");
    r.allow({"fv", "fs"});
    s.robot.fv = r.number_or("fv", s.robot.fv);
    s.robot.fs = r.number_or("fs", s.robot.fs);
    require_non_negative("robot.fv", s.robot.fv);
    require_non_negative("robot.fs", s.robot.fs);
  }
  s.fv_range = {s.robot.fv, s.robot.fv};
  s.fs_range = {s.robot.fs, s.robot.fs};

  const Node wps = top.child("waypoints");
  if (!wps.raw().IsSequence() || wps.raw().size() < 2)
    throw InvalidParameter("waypoints: must list at least two waypoints");
  for (std::size_t i = 0; i < wps.raw().size(); ++i) {
    const Node w(wps.raw()[i], fmt::format("waypoints[{}]", i));
    w.allow({"name", "x_m", "y_m", "q2_branch"});
    Waypoint wp{require_identifier(fmt::format("waypoints[{}].name", i), w.text("name")),
                {w.number("x_m"), w.number("y_m")}, {}};
    const std::string branch = w.has("q2_branch") ? w.text("q2_branch") : "negative";
    if (branch != "negative" && branch != "positive")
      throw InvalidParameter(fmt::format("waypoints[{}].q2_branch: '{}' must be negative or positive", i, branch));
    const auto q = plants::inverse_kinematics(s.robot, wp.xy, branch == "positive");
    if (!q)
      throw InvalidParameter(fmt::format(
          "waypoints[{}] ({}): ({}, {}) m is out of the arm's reach: |p| = {:.4f} m must lie in "
          "[|d1 - d2|, d1 + d2] = [{}, {}] m (5.149)",
          i, wp.name, wp.xy(0), wp.xy(1), wp.xy.norm(), std::abs(s.robot.d1 - s.robot.d2),
          s.robot.d1 + s.robot.d2));
    wp.q = *q;
    s.waypoints.push_back(wp);
  }

  if (top.has("payload")) {
    const Node p = top.child("payload");
    p.allow({"mass_kg", "pick_at"});
    s.payload_kg = p.number("mass_kg");
    require_non_negative("payload.mass_kg", s.payload_kg);
    s.pick_at = p.text("pick_at");
    bool found = false;
    for (const auto& w : s.waypoints) found |= w.name == s.pick_at;
    if (!found) throw InvalidParameter(fmt::format("payload.pick_at: '{}' names no waypoint", s.pick_at));
  }
  s.payload_range = {s.payload_kg, s.payload_kg};

  const Node ctrl = top.child("controller");
  if (ctrl.raw().IsSequence()) {
    if (ctrl.raw().size() != 2) throw InvalidParameter("controller: a list needs one block per joint (2)");
    for (int j = 0; j < 2; ++j)
      std::tie(s.joints[j], s.mu_e_fraction[j]) =
          read_controller(Node(ctrl.raw()[j], fmt::format("controller[{}]", j)));
  } else {
    const auto [p, f] = read_controller(ctrl);
    s.joints = {p, p};
    s.mu_e_fraction = {f, f};
  }

  if (top.has("initial")) {
    const Node i = top.child("initial");
    i.allow({"q_halfwidth_deg", "qdot_halfwidth_deg_s"});
    const auto qh = i.pair("q_halfwidth_deg");
    const auto vh = i.pair("qdot_halfwidth_deg_s");
    for (int j = 0; j < 2; ++j) {
      require_non_negative(fmt::format("initial.q_halfwidth_deg[{}]", j), qh[j]);
      require_non_negative(fmt::format("initial.qdot_halfwidth_deg_s[{}]", j), vh[j]);
      s.q_halfwidth(j) = core::deg2rad(qh[j]);
      s.qdot_halfwidth(j) = core::deg2rad(vh[j]);
    }
  }

  const Node sim = top.child("simulation");
  sim.allow({"dt_s", "integrator", "hold_s", "run_to_tf", "max_segment_s"});
  s.dt = sim.number("dt_s");
  if (!(s.dt > 0)) throw InvalidParameter("simulation.dt_s", s.dt, "must be > 0", "sampled-data loop");
  if (sim.has("integrator")) {
    const auto integ = sim.text("integrator");
    if (integ != "euler" && integ != "rk4")
      throw InvalidParameter(fmt::format("simulation.integrator: '{}' must be euler or rk4", integ));
    s.integration = integ == "rk4" ? Integration::kRk4 : Integration::kEuler;
  }
  s.hold_s = sim.number_or("hold_s", s.hold_s);
  require_non_negative("simulation.hold_s", s.hold_s);
  if (sim.has("run_to_tf")) s.run_to_tf = sim.boolean("run_to_tf");
  s.max_segment_s = sim.number_or("max_segment_s", s.max_segment_s);
  if (!(s.max_segment_s > 0))
    throw InvalidParameter("simulation.max_segment_s", s.max_segment_s, "must be > 0", "simulation");

  if (top.has("campaign")) {
    const Node m = top.child("campaign");
    m.allow({"payload_kg", "fv", "fs", "q0_perturb_deg", "seed"});
    if (m.has("payload_kg")) s.payload_range = m.range("payload_kg");
    if (m.has("fv")) s.fv_range = m.range("fv");
    if (m.has("fs")) s.fs_range = m.range("fs");
    require_non_negative("campaign.payload_kg[0]", s.payload_range[0]);
    require_non_negative("campaign.fv[0]", s.fv_range[0]);
    require_non_negative("campaign.fs[0]", s.fs_range[0]);
    s.q0_perturb = core::deg2rad(m.number_or("q0_perturb_deg", 0));
    require_non_negative("campaign.q0_perturb_deg", s.q0_perturb);
    s.seed = static_cast<unsigned long long>(m.integer_or("seed", 0, kMaxSeed, 1, "campaign"));
  }
  if (top.has("thesis")) s.thesis = yaml_to_json(top.raw()["thesis"], "thesis");
  check_thesis_block(s.thesis, "thesis");
  return s;
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "constrained_smc");
  const Node top(root, "");
  std::set<std::string> keys = robot_task_keys();
  keys.insert("constraints");
  top.allow(keys);
  Scenario s = read_robot_task(top);
  read_constraints(top.child("constraints"), s);
  return s;
}

double steps_per_run(const Scenario& s) {
  return static_cast<double>(s.waypoints.size() - 1) * std::ceil(s.max_segment_s / s.dt);
}

Scenario campaign_view(const Scenario& s) {
  Scenario c = s;
  c.q_halfwidth.array() += s.q0_perturb;
  return c;
}

}  // namespace smcv::analysis
