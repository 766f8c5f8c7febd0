#include "analysis/studies/constrained_smc/scenario.hpp"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::analysis {

using core::InvalidParameter;
using namespace schema;

std::vector<Field> csmc_fields(bool plant_bounds) {
  std::vector<Field> f = {
      number("mu_r", "1/s", "reaching rate of sigma_r", "(5.44)").above(0),
      either("mu_c", "1/s", "reaching rates of sigma_c1, sigma_c2 (Section 5.1.2 allows two)", "(5.49)").above(0)
          .of("mu_c1, mu_c2").rule(">= mu_r (Theorem 12)"),
      number("mu_alpha", "1/s", "mu_alpha of alpha = eta_dot_M / eta_m + mu_alpha", "(5.41)").above(0),
      number("beta", "", "gain of the terminal manifold sigma_r", "(5.39)").above(0),
      number("gamma", "", "exponent of the terminal manifold", "(5.39)").above(0).below(1),
      number("eps_r", "y/s", "boundary layer width around sigma_r = 0", "(5.56)").above(0),
      either("eps_c", "y/s", "boundary layer widths around sigma_c1 = 0, sigma_c2 = 0", "(5.57)").above(0)
          .of("eps_c1, eps_c2"),
      number("eta_dot_M", "y/s^2", "bound of |d eta_ci / dt|, above sup |l'| of the bound", "(5.38)").above(0),
      number("eta_m", "y/s", "lower bound of eta_ci: 0 < eta_m < b_c - eps_c,M", "(5.37)").above(0)};
  if (plant_bounds) {
    f.push_back(number("Psi_M", "y/s^2", "bound of the uncertainty |Psi| the law assumes", "(5.34)").at_least(0));
    f.push_back(number("Gamma_m", "", "lower bound of the input gain Gamma the law assumes", "(5.34)").above(0));
    f.push_back(number("Gamma_M", "", "upper bound of the input gain Gamma the law assumes", "(5.34)")
                    .rule(">= Gamma_m"));
  }
  return f;
}

Field mu_e_fraction_field() {
  return number("mu_e_fraction", "", "mu_e = fraction eta_m sqrt2, the reaching rate of the error bound", "(5.102)")
      .above(0).at_most(1);
}

controllers::CsmcParams read_csmc(const Reader& n, controllers::CsmcParams p) {
  for (const auto& [name, member] : controllers::kCsmcFields)
    if (n.declares(name)) p.*member = n.number(name);
  for (const auto& [name, member] : controllers::kCsmcConstraintFields) p.*member = n.either(name);
  for (const auto& h : controllers::check(p))
    if (!h.holds) throw InvalidParameter(fmt::format("{}: {} ({})", n.path(), h.detail, h.equation));
  return p;
}

namespace {

const Section& controller_section() {
  static const Section s = [] {
    Section c{"the constrained SMC of Algorithms 2-3, Table 5.3 names; y is a joint angle [rad]", csmc_fields(true), "",
              {"mu_c1, mu_c2 >= mu_r (Theorem 12)", "Gamma_m <= Gamma_M (5.34)"}};
    c.fields.push_back(mu_e_fraction_field());
    return c;
  }();
  return s;
}

const Section& robot_section() {
  static const Section s{"friction of the true plant (the model has none)", {
      number("fv", "N m s/rad", "viscous friction coefficient", "(5.142)").at_least(0)
          .optional("the robot model's value (Table 5.1)"),
      number("fs", "N m", "Coulomb friction coefficient", "(5.142)").at_least(0)
          .optional("the robot model's value (Table 5.1)"),
      numbers("tau_max_Nm", 2, 2, "N m", "the actuators' torque limit |tau_j| <= tau_max_j, an assumption of every run "
              "(the thesis's robot has none; design needs one)", "(5.152)").above(0).of("joint 1, joint 2")
          .optional("none")}};
  return s;
}

const Section& waypoint_section() {
  static const Section s{"a point the end effector visits; its joint angles come from inverse kinematics", {
      name("name", "names the waypoint in outputs"),
      number("x_m", "m", "x of the end effector", "(5.149)"),
      number("y_m", "m", "y of the end effector", "(5.149)").rule("|(x, y)| in [|d1 - d2|, d1 + d2] (the arm's reach)"),
      choice("q2_branch", {"negative", "positive"}, "which elbow solution of the inverse kinematics", "(5.149)")
          .optional("negative")}};
  return s;
}

const Section& payload_section() {
  static const Section s{"a payload picked up on the way", {
      number("mass_kg", "kg", "payload mass: Fy = mass 9.81 N from the move leaving pick_at", "(5.142)").at_least(0),
      name("pick_at", "the waypoint where the payload is picked up").rule("names a waypoint")}};
  return s;
}

const Section& initial_section() {
  static const Section s{"the initial box around the first waypoint", {
      numbers("q_halfwidth_deg", 2, 2, "deg", "half-widths of the joint angles' box", "Proposition 16").at_least(0)
          .of("joint 1, joint 2"),
      numbers("qdot_halfwidth_deg_s", 2, 2, "deg/s", "half-widths of the joint speeds' box", "Proposition 16").at_least(0)
          .of("joint 1, joint 2")}};
  return s;
}

const Section& simulation_section() {
  static const Section s{"the sampled-data loop", {
      number("dt_s", "s", "sampling time: the law is held over each interval", "sampled-data loop").above(0),
      choice("integrator", {"euler", "rk4"}, "the plant's integration over one interval (euler as in the thesis)",
             "sampled-data loop").optional("euler"),
      number("hold_s", "s", "time kept at a waypoint after reaching it, before the next move", "simulation").at_least(0)
          .optional(0.5),
      boolean("run_to_tf", "extend every move to its guaranteed convergence time tf", "(5.118)").optional(1),
      number("max_segment_s", "s", "the longest a move may run", "simulation").above(0).optional(120)}};
  return s;
}

const Section& campaign_section() {
  static const Section s{"the Monte-Carlo campaign's ranges (drawn per run)", {
      range("payload_kg", "kg", "payload mass range", "(5.142)").at_least(0).optional("the payload block's mass"),
      range("fv", "N m s/rad", "viscous friction range", "(5.142)").at_least(0).optional("robot.fv"),
      range("fs", "N m", "Coulomb friction range", "(5.142)").at_least(0).optional("robot.fs"),
      number("q0_perturb_deg", "deg", "widens the initial box of every joint", "Proposition 16").at_least(0).optional(0),
      integer("seed", 0, kMaxSeed, "the campaign's seed (--seed overrides it)", "campaign").optional(1)}};
  return s;
}

const Section& constraints_section() {
  static const Section s{"the velocity bound l(er) = min(a_c er^2 + b_c, c_c) of both joints", {
      number("a_c", "1/(rad s)", "curvature of the bound", "(5.151)").at_least(0),
      number("b_c_deg_s", "deg/s", "the bound at er = 0", "(5.151)").above(0),
      number("c_c_deg_s", "deg/s", "the bound's cap", "(5.151)").rule(">= b_c_deg_s")}};
  return s;
}

}  // namespace

std::vector<Field> robot_task_fields() {
  return {section("robot", robot_section(), "the true plant's friction and torque limit").optional("Table 5.1"),
          section_list("waypoints", waypoint_section(), 2, 1000, "the points visited in order"),
          section("payload", payload_section(), "a payload").optional("none"),
          section_or_list("controller", controller_section(), 2, "joint", "the constrained SMC of each joint"),
          section("initial", initial_section(), "the initial box").optional("the first waypoint at rest"),
          section("simulation", simulation_section(), "the sampled-data loop"),
          section("campaign", campaign_section(), "the Monte-Carlo ranges").optional("the nominal values, seed 1"),
          free("thesis", "the thesis's printed values, shown beside the suite's").optional("none")};
}

Scenario read_robot_task(const Reader& top) {
  Scenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");

  if (top.has("robot")) {
    const Reader r = top.child("robot");
    s.robot.fv = r.number_or("fv", s.robot.fv);
    s.robot.fs = r.number_or("fs", s.robot.fs);
    if (r.has("tau_max_Nm")) {
      const auto limit = r.pair("tau_max_Nm");
      s.tau_max = {limit[0], limit[1]};
    }
    r.done();
  }
  s.fv_range = {s.robot.fv, s.robot.fv};
  s.fs_range = {s.robot.fs, s.robot.fs};

  for (const Reader& w : top.items("waypoints")) {
    Waypoint wp{w.text("name"), {w.number("x_m"), w.number("y_m")}, {}};
    const auto q = plants::inverse_kinematics(s.robot, wp.xy, w.text("q2_branch") == "positive");
    if (!q)
      throw InvalidParameter(fmt::format(
          "{} ({}): ({}, {}) m is out of the arm's reach: |p| = {:.4f} m must lie in "
          "[|d1 - d2|, d1 + d2] = [{}, {}] m (5.149)",
          w.path(), wp.name, wp.xy(0), wp.xy(1), wp.xy.norm(), std::abs(s.robot.d1 - s.robot.d2),
          s.robot.d1 + s.robot.d2));
    wp.q = *q;
    s.waypoints.push_back(wp);
    w.done();
  }

  if (top.has("payload")) {
    const Reader p = top.child("payload");
    s.payload_kg = p.number("mass_kg");
    s.pick_at = p.text("pick_at");
    bool found = false;
    for (const auto& w : s.waypoints) found |= w.name == s.pick_at;
    if (!found) p.fail("pick_at", fmt::format("'{}' names no waypoint", s.pick_at));
    p.done();
  }
  s.payload_range = {s.payload_kg, s.payload_kg};

  const auto blocks = top.items("controller");
  for (std::size_t j = 0; j < 2; ++j) {
    const Reader& c = blocks[std::min(j, blocks.size() - 1)];
    s.joints[j] = read_csmc(c);
    s.mu_e_fraction[j] = c.number("mu_e_fraction");
    c.done();
  }

  if (top.has("initial")) {
    const Reader i = top.child("initial");
    const auto qh = i.pair("q_halfwidth_deg");
    const auto vh = i.pair("qdot_halfwidth_deg_s");
    for (int j = 0; j < 2; ++j) {
      s.q_halfwidth(j) = core::deg2rad(qh[j]);
      s.qdot_halfwidth(j) = core::deg2rad(vh[j]);
    }
    i.done();
  }

  const Reader sim = top.child("simulation");
  s.dt = sim.number("dt_s");
  s.integration = sim.text("integrator") == "rk4" ? Integration::kRk4 : Integration::kEuler;
  s.hold_s = sim.number("hold_s");
  s.run_to_tf = sim.boolean("run_to_tf");
  s.max_segment_s = sim.number("max_segment_s");
  sim.done();

  if (top.has("campaign")) {
    const Reader m = top.child("campaign");
    if (m.has("payload_kg")) s.payload_range = m.range("payload_kg");
    if (m.has("fv")) s.fv_range = m.range("fv");
    if (m.has("fs")) s.fs_range = m.range("fs");
    s.q0_perturb = core::deg2rad(m.number("q0_perturb_deg"));
    s.seed = static_cast<unsigned long long>(m.integer("seed"));
    m.done();
  }
  s.thesis = top.free("thesis");
  check_thesis_block(s.thesis, "thesis");
  return s;
}

const Section& constrained_smc_schema() {
  static const Section s = [] {
    auto fields = robot_task_fields();
    fields.push_back(section("constraints", constraints_section(), "the velocity bound (5.151)"));
    return top_level("constrained_smc", "Section 5.1: constrained SMC (Algorithm 3) on the two-link robot, a move "
                     "between waypoints under the velocity bound (5.151)", std::move(fields));
  }();
  return s;
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const Reader top = open_scenario(root, path, "constrained_smc", constrained_smc_schema());
  Scenario s = read_robot_task(top);
  const Reader c = top.child("constraints");
  s.bound.a_c = c.number("a_c");
  s.bound.b_c = core::deg2rad(c.number("b_c_deg_s"));
  s.bound.c_c = core::deg2rad(c.number("c_c_deg_s"));
  if (!(s.bound.b_c <= s.bound.c_c))
    c.fail("c_c_deg_s", c.number("c_c_deg_s"), fmt::format("be >= b_c_deg_s = {}", c.number("b_c_deg_s")));
  c.done();
  top.done();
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
