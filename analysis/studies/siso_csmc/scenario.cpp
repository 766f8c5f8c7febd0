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

SisoScenario load_siso_scenario(const std::string& path, bool allow_unsafe) {
  const Node top(load_yaml_file(path), "");
  require_kind(top.raw(), path, "siso_csmc");
  top.allow({"kind", "format_version", "name", "description", "controller", "constraints", "plant", "initial",
             "simulation", "campaign", "falsify", "reach"});
  SisoScenario s;
  s.name = require_identifier("name", top.text("name"));
  s.description = top.has("description") ? top.text("description") : "";
  {
    const Node c = top.child("controller");
    std::set<std::string> keys = {"mu_e_fraction", "algorithm"};
    for (const auto& f : controllers::kCsmcFields) keys.insert(f.first);
    for (const auto& f : controllers::kCsmcConstraintFields) keys.insert(f.first);
    c.allow(keys);
    const long long algorithm = c.integer("algorithm", 2, 3, "Algorithm 2 (ideal) or 3 (practical), Section 5.1.3");
    s.ideal = algorithm == 2;
    // read_controller allows only its own keys: hand it the block without `algorithm`.
    YAML::Node rest = YAML::Clone(c.raw());
    rest.remove("algorithm");
    std::tie(s.params, s.mu_e_fraction) = read_controller(Node(rest, "controller"));
  }
  {
    const Node c = top.child("constraints");
    c.allow({"a_c", "b_c", "c_c"});
    s.bound = {c.number("a_c"), c.number("b_c"), c.number("c_c")};
    for (const auto& h : controllers::check(s.bound))
      if (!h.holds) throw InvalidParameter(fmt::format("constraints: {} ({})", h.detail, h.equation));
  }
  {
    const Node c = top.child("plant");
    c.allow({"Psi_M", "Gamma_m", "Gamma_M"});
    s.plant = {c.number("Psi_M"), c.number("Gamma_m"), c.number("Gamma_M")};
    require_non_negative("plant.Psi_M", s.plant.Psi_M, "(5.34)");
    require_positive("plant.Gamma_m", s.plant.Gamma_m, "(5.34)");
    if (!(s.plant.Gamma_m <= s.plant.Gamma_M))
      throw InvalidParameter("plant.Gamma_M", s.plant.Gamma_M, fmt::format("must be >= plant.Gamma_m = {}", s.plant.Gamma_m), "(5.34)");
    if (!allow_unsafe)
      for (const auto& h : plant_hypotheses(s))
        if (!h.holds)
          throw InvalidParameter(fmt::format("plant: {} ({}); --allow-unsafe runs it anyway, as a variant the claims do not cover",
                                             h.detail, h.equation));
  }
  {
    const Node c = top.child("initial");
    c.allow({"er", "ydot"});
    const Range er = c.range("er"), yd = c.range("ydot");
    s.initial = {er[0], er[1], yd[0], yd[1]};
  }
  {
    const Node c = top.child("simulation");
    c.allow({"dt", "steps", "hold_steps"});
    s.dt = c.number("dt");
    require_positive("simulation.dt", s.dt, "sampling time of the Euler loop");
    s.steps = c.integer("steps", 1, 100000000, "sampling steps of the horizon");
    s.hold_steps = static_cast<int>(c.integer("hold_steps", 1, 100000000, "steps a drawn disturbance holds"));
  }
  {
    const Node c = top.child("campaign");
    c.allow({"seed"});
    s.seed = static_cast<unsigned long long>(c.integer("seed", 0, 4294967295LL, "campaign seed"));
  }
  {
    const Node c = top.child("falsify");
    c.allow({"segments"});
    s.segments = static_cast<int>(c.integer("segments", 1, 64, "piecewise-constant disturbance levels searched"));
  }
  {
    const Node c = top.child("reach");
    c.allow({"steps", "cell_er", "cell_ydot", "split", "snap_every", "max_boxes"});
    s.reach_steps = c.integer("steps", 1, 10000000, "reach horizon in sampling steps");
    s.cell_er = c.number("cell_er");
    s.cell_ydot = c.number("cell_ydot");
    require_positive("reach.cell_er", s.cell_er, "grid of the paving");
    require_positive("reach.cell_ydot", s.cell_ydot, "grid of the paving");
    s.split = static_cast<int>(c.integer("split", 1, 16, "sub-boxes per cell side"));
    s.snap_every = static_cast<int>(c.integer("snap_every", 1, 1000, "steps between two coverings by the grid"));
    s.max_boxes = c.integer("max_boxes", 1, 10000000, "cells one step may hold");
  }
  return s;
}

}  // namespace smcv::analysis
