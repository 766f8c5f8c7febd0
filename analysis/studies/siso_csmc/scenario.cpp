#include "analysis/studies/siso_csmc/scenario.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/yaml_node.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

std::vector<core::Hypothesis> plant_hypotheses(const SisoScenario& s) {
  const auto& p = s.params;
  const auto& b = s.plant;
  return {{"plant.Psi_M <= controller.Psi_M", "(5.34)", b.Psi_M <= p.Psi_M,
           fmt::format("plant.Psi_M = {} exceeds the bound the law assumes, controller.Psi_M = {}", b.Psi_M, p.Psi_M)},
          {"plant.Gamma_m >= controller.Gamma_m", "(5.34)", b.Gamma_m >= p.Gamma_m,
           fmt::format("plant.Gamma_m = {} is below controller.Gamma_m = {}", b.Gamma_m, p.Gamma_m)},
          {"plant.Gamma_M <= controller.Gamma_M", "(5.34)", b.Gamma_M <= p.Gamma_M,
           fmt::format("plant.Gamma_M = {} exceeds controller.Gamma_M = {}", b.Gamma_M, p.Gamma_M)}};
}

SisoScenario undersized_gain(const SisoScenario& s, double divisor) {
  SisoScenario v = s;
  v.name = s.name + "_undersized_gain";
  v.params.Gamma_m *= divisor, v.params.Gamma_M *= divisor;
  return v;
}

proofs_check::JointProblem siso_problem(const SisoScenario& s) {
  proofs_check::JointProblem pr;
  pr.params = s.params;
  pr.bound = s.bound;
  pr.initial = s.initial;
  pr.mu_e = s.mu_e_fraction * s.params.eta_m * std::numbers::sqrt2;
  return pr;
}

std::vector<schema::Field> channel_controller_fields() {
  using namespace schema;
  std::vector<Field> f{integer("algorithm", 2, 3, "Algorithm 2 (ideal) or 3 (practical)", "Section 5.1.3")};
  for (auto& c : csmc_fields(true)) f.push_back(std::move(c));
  f.push_back(mu_e_fraction_field());
  return f;
}

std::vector<schema::Field> channel_constraint_fields() {
  using namespace schema;
  return {number("a_c", "1/(y s)", "curvature of the bound", "(5.151)").at_least(0),
          number("b_c", "y/s", "the bound at er = 0", "(5.151)").above(0),
          number("c_c", "y/s", "the bound's cap", "(5.151)").rule(">= b_c")};
}

void read_channel_law(const schema::Reader& controller, const schema::Reader& constraints, SisoScenario& s) {
  s.ideal = controller.integer("algorithm") == 2;
  s.params = read_csmc(controller);
  s.mu_e_fraction = controller.number("mu_e_fraction");
  controller.done();
  s.bound = {constraints.number("a_c"), constraints.number("b_c"), constraints.number("c_c")};
  for (const auto& h : controllers::check(s.bound))
    if (!h.holds) throw InvalidParameter(fmt::format("constraints: {} ({})", h.detail, h.equation));
  constraints.done();
}

const schema::Section& siso_csmc_schema() {
  using namespace schema;
  static const Section controller{"the constrained SMC of Section 5.1.3, Table 5.3 names; y is the plant's output",
                                  channel_controller_fields(), "", {"mu_c1, mu_c2 >= mu_r (Theorem 12)", "Gamma_m <= Gamma_M (5.34)"}};
  static const Section constraints{"the velocity bound l(er) = min(a_c er^2 + b_c, c_c)", channel_constraint_fields()};
  static const Section plant{"what the plant y'' = Psi + Gamma u may do: every admissible Psi, Gamma", {
      number("Psi_M", "y/s^2", "bound of |Psi|", "(5.34)").at_least(0).rule("<= controller.Psi_M (else --allow-unsafe)"),
      number("Gamma_m", "", "lower bound of Gamma", "(5.34)").above(0).rule(">= controller.Gamma_m"),
      number("Gamma_M", "", "upper bound of Gamma", "(5.34)").rule(">= Gamma_m, <= controller.Gamma_M")}};
  static const Section initial{"the box of initial states", {
      range("er", "y", "initial tracking error er", "(5.33)"),
      range("ydot", "y/s", "initial output rate y'", "(5.33)")}};
  static const Section simulation{"the sampled-data Euler loop", {
      number("dt", "s", "sampling time", "sampled-data loop").above(0),
      integer("steps", 1, 100000000, "sampling steps of the horizon", "simulation"),
      integer("hold_steps", 1, 100000000, "steps a drawn disturbance level holds", "simulation")}};
  static const Section campaign{"the campaign", {
      integer("seed", 0, 4294967295LL, "the campaign's seed (--seed overrides it)", "campaign")}};
  static const Section falsify{"the falsification search", {
      integer("segments", 1, 64, "piecewise-constant disturbance levels searched", "falsification")}};
  static const Section reach{"the interval reachability of the sampled loop", reach_fields()};
  static const Section top = top_level("siso_csmc", "Section 5.1.2: the relative-degree-two SISO family y'' = Psi + "
                                       "Gamma u under Algorithm 2 or 3, its campaign, falsification and reachability", {
      section("controller", controller, "the law"),
      section("constraints", constraints, "the bound (5.151)"),
      section("plant", plant, "the plant class (5.34)"),
      section("initial", initial, "the initial box"),
      section("simulation", simulation, "the loop"),
      section("campaign", campaign, "the campaign"),
      section("falsify", falsify, "the falsification"),
      section("reach", reach, "the reachability")});
  return top;
}

std::vector<schema::Field> reach_fields() {
  using namespace schema;
  return {integer("steps", 1, 10000000, "reach horizon in sampling steps", "reachability"),
          number("cell_er", "y", "the paving's grid in er", "reachability").above(0),
          number("cell_ydot", "y/s", "the paving's grid in y'", "reachability").above(0),
          integer("split", 1, 16, "sub-boxes per cell side", "reachability"),
          integer("snap_every", 1, 1000, "steps between two coverings by the grid", "reachability"),
          integer("max_boxes", 1, 10000000, "cells one step may hold", "reachability")};
}

void read_reach(const schema::Reader& c, SisoScenario& s) {
  s.reach_steps = c.integer("steps");
  s.cell_er = c.number("cell_er");
  s.cell_ydot = c.number("cell_ydot");
  s.split = static_cast<int>(c.integer("split"));
  s.snap_every = static_cast<int>(c.integer("snap_every"));
  s.max_boxes = c.integer("max_boxes");
  c.done();
}

SisoScenario load_siso_scenario(const std::string& path, bool allow_unsafe) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "siso_csmc", siso_csmc_schema());
  SisoScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  read_channel_law(top.child("controller"), top.child("constraints"), s);
  {
    const auto c = top.child("plant");
    s.plant = {c.number("Psi_M"), c.number("Gamma_m"), c.number("Gamma_M")};
    if (!(s.plant.Gamma_m <= s.plant.Gamma_M))
      c.fail("Gamma_M", s.plant.Gamma_M, fmt::format("be >= plant.Gamma_m = {}", s.plant.Gamma_m));
    c.done();
    if (!allow_unsafe)
      for (const auto& h : plant_hypotheses(s))
        if (!h.holds)
          throw InvalidParameter(fmt::format("plant: {} ({}); --allow-unsafe runs it anyway, as a variant the claims do not cover",
                                             h.detail, h.equation));
  }
  {
    const auto c = top.child("initial");
    const Range er = c.range("er"), yd = c.range("ydot");
    s.initial = {er[0], er[1], yd[0], yd[1]};
    c.done();
  }
  {
    const auto c = top.child("simulation");
    s.dt = c.number("dt");
    s.steps = c.integer("steps");
    s.hold_steps = static_cast<int>(c.integer("hold_steps"));
    c.done();
  }
  {
    const auto c = top.child("campaign");
    s.seed = static_cast<unsigned long long>(c.integer("seed"));
    c.done();
  }
  {
    const auto c = top.child("falsify");
    s.segments = static_cast<int>(c.integer("segments"));
    c.done();
  }
  read_reach(top.child("reach"), s);
  top.done();
  return s;
}

}  // namespace smcv::analysis
