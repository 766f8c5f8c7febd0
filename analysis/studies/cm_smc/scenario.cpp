#include "analysis/studies/cm_smc/scenario.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

CstrController read_controller(const std::string& path, const std::string& name) {
  if (name == "CM-SMC") return CstrController::kCmSmc;
  if (name == "A-SMC") return CstrController::kAsmc;
  if (name == "Huang-ASMC") return CstrController::kHuang;
  if (name == "PC") return CstrController::kPredictive;
  throw InvalidParameter(fmt::format("{}: '{}' must be CM-SMC, A-SMC, Huang-ASMC or PC", path, name));
}

}  // namespace

std::string display_name(const CstrExperiment& x, CstrController c) {
  return c == CstrController::kPredictive ? fmt::format("PC np={}", x.pc.np) : controller_name(c);
}

CmSmcScenario load_cm_smc_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "cm_smc");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "plant", "identification", "predictive", "cm_smc",
             "a_smc", "huang", "sliding", "units", "timing", "training", "references", "theorem6", "controllers",
             "thesis"});
  CmSmcScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  CstrExperiment& x = s.experiment;

  const Node plant = top.child("plant");
  plant.allow({"parameters", "x0"});
  const std::string which = plant.text("parameters");
  if (which == "nominal") x.plant = plants::cstr_nominal();
  else if (which == "real") x.plant = plants::cstr_real();
  else throw InvalidParameter(fmt::format("plant.parameters: '{}' must be nominal or real (Table 3.1)", which));
  const auto x0 = plant.pair("x0");
  x.x0 = {x0[0], x0[1]};
  require_positive("plant.x0[0]", x0[0], "(4.93): x1 > 0");
  require_positive("plant.x0[1]", x0[1], "(4.93): x2 > 0");

  const Node id = top.child("identification");
  id.allow({"ny", "nu", "alpha", "beta", "P0", "zeta0"});
  x.shape = {2, 1, static_cast<int>(id.integer("ny", 1, 100, "(4.5)")), static_cast<int>(id.integer("nu", 1, 100, "(4.5)"))};
  require_hypotheses_at("identification", plants::check(x.shape));
  x.kalman = {id.number("alpha"), id.number("beta"), id.number("P0"), id.number("zeta0")};
  require_hypotheses_at("identification", estimators::check(x.kalman));

  const Node u = top.child("units");
  u.allow({"concentration", "time"});
  const std::string conc = u.text("concentration"), time = u.text("time");
  if (conc == "mol/l") x.concentration_scale = 1;
  else if (conc == "mol/m3") x.concentration_scale = 1000;
  else throw InvalidParameter(fmt::format("units.concentration: '{}' must be mol/l or mol/m3", conc));
  if (time == "min") x.controller_time_unit_s = 60;
  else if (time == "s") x.controller_time_unit_s = 1;
  else throw InvalidParameter(fmt::format("units.time: '{}' must be min or s", time));

  const Node pr = top.child("predictive");
  pr.allow({"np", "nc", "Q_cont", "R_cont", "u_max_K", "solver", "tolerance", "reference"});
  x.pc.np = static_cast<int>(pr.integer("np", 1, 10000, "(4.29)"));
  x.pc.nc = static_cast<int>(pr.integer("nc", 1, 10000, "(4.29)"));
  x.pc.L = (Eigen::MatrixXd(1, 2) << 1, 0).finished();   // z = x1 (4.78)
  const double q = pr.number("Q_cont"), r = pr.number("R_cont"), u_max = pr.number("u_max_K");
  require_non_negative("predictive.Q_cont", q, "(4.29): Q_cont must be positive semi-definite");
  require_positive("predictive.R_cont", r, "(4.29): R_cont must be positive definite");
  require_positive("predictive.u_max_K", u_max, "(4.76): |Delta Tc| <= u_max");
  x.pc.Q_cont = Eigen::MatrixXd::Constant(1, 1, q);
  x.pc.R_cont = Eigen::MatrixXd::Constant(1, 1, r);
  x.pc.u_min = Eigen::VectorXd::Constant(1, -u_max);
  x.pc.u_max = Eigen::VectorXd::Constant(1, u_max);
  x.pc.fallback_u = Eigen::VectorXd::Zero(1);
  const std::string solver = pr.text("solver");
  const auto algorithm = controllers::qp_algorithm_named(solver);
  if (!algorithm)
    throw InvalidParameter(fmt::format("predictive.solver: '{}' must be quickqp, bleic, denseaul or denseipm (ALGLIB minqp)",
                                       solver));
  x.pc.algorithm = *algorithm;
  x.pc.tolerance = pr.number("tolerance");
  const std::string reference = pr.text("reference");
  if (reference == "current") x.pc_ahead = 0;
  else if (reference == "next") x.pc_ahead = 1;
  else throw InvalidParameter(fmt::format("predictive.reference: '{}' must be current (z_ref,k in the augmented state (4.36), "
                                          "as printed) or next (z_ref,k+1)", reference));
  require_hypotheses_at("predictive", controllers::check(x.pc, x.shape));

  const Node cm = top.child("cm_smc");
  cm.allow({"psi", "p", "xi", "kappa", "k0"});
  x.cm = {cm.number("psi"), cm.number("p"), cm.number("xi"), cm.number("kappa"), cm.number("k0"), u_max};
  require_hypotheses_at("cm_smc", controllers::check(x.cm));
  const Node a = top.child("a_smc");
  a.allow({"eps1", "k1bar", "k3bar", "tau1", "k0", "gamma0"});
  x.asmc = {a.number("eps1"), a.number("k1bar"), a.number("k3bar"), a.number("tau1"), a.number("k0"),
            a.number("gamma0"), u_max};
  require_hypotheses_at("a_smc", controllers::check(x.asmc));
  const Node hu = top.child("huang");
  hu.allow({"kappa", "k0"});
  x.huang = {hu.number("kappa"), hu.number("k0"), u_max};
  require_hypotheses_at("huang", controllers::check(x.huang));
  const Node sl = top.child("sliding");
  sl.allow({"lambda"});
  x.lambda = sl.number("lambda");
  require_positive("sliding.lambda", x.lambda, "(4.82): lambda > 0");

  const Node t = top.child("timing");
  t.allow({"Ts_s", "substeps", "training_min", "run_min"});
  x.Ts_s = t.number("Ts_s");
  require_positive("timing.Ts_s", x.Ts_s, "(4.63)");
  x.substeps = static_cast<int>(t.integer("substeps", 1, 100000, "(4.62)-(4.63): the SMC's fine step"));
  x.training_min = t.number("training_min");
  require_non_negative("timing.training_min", x.training_min, "(4.95)");
  x.run_min = t.number("run_min");
  require_positive("timing.run_min", x.run_min, "(4.94)");

  const Node tr = top.child("training");
  tr.allow({"segment_s", "period_range_s", "amplitude_range_K", "seed"});
  x.training.segment_s = tr.number("segment_s");
  require_positive("training.segment_s", x.training.segment_s, "(4.95)");
  const Range period = tr.range("period_range_s"), amp = tr.range("amplitude_range_K");
  require_positive("training.period_range_s[0]", period[0], "(4.95): omega = 2 pi / period");
  x.training.omega_lo = 2 * std::numbers::pi / period[1];
  x.training.omega_hi = 2 * std::numbers::pi / period[0];
  x.training.A_lo = amp[0];
  x.training.A_hi = amp[1];
  x.training.seed = static_cast<unsigned long long>(tr.integer("seed", 0, kMaxSeed));

  const Node refs = top.child("references");
  if (!refs.raw().IsSequence() || refs.raw().size() == 0 || refs.raw().size() > 1000)
    throw InvalidParameter("references: must be a list of 1 to 1000 {until_min, value_mol_l} steps (4.94)");
  double last = 0;
  for (std::size_t i = 0; i < refs.raw().size(); ++i) {
    const Node r(refs.raw()[i], fmt::format("references[{}]", i));
    r.allow({"until_min", "value_mol_l"});
    ReferenceStep step{r.number("until_min"), r.number("value_mol_l")};
    if (!(step.until_min > last))
      throw InvalidParameter(r.path() + ".until_min", step.until_min, fmt::format("must exceed the previous step's {}", last),
                             "(4.94)");
    require_positive(r.path() + ".value_mol_l", step.value, "(4.93): z_ref > 0 keeps x1 > 0");
    last = step.until_min;
    x.references.push_back(step);
  }
  if (last < x.run_min)
    throw InvalidParameter("references", last, fmt::format("must cover the run (run_min = {})", x.run_min), "(4.94)");

  const Node th = top.child("theorem6");
  th.allow({"box_x1_mol_l", "box_x2_K", "cells", "excursion_radius_x1_mol_l", "excursion_radius_x2_K"});
  const Range b1 = th.range("box_x1_mol_l"), b2 = th.range("box_x2_K");
  x.box = {b1[0], b1[1], b2[0], b2[1]};
  require_hypotheses_at("theorem6", proofs_check::check(x.box));
  x.box_cells = static_cast<int>(th.integer("cells", 1, 256, "the enclosures' sub-boxes per axis"));
  x.excursion_r1 = th.number("excursion_radius_x1_mol_l");
  x.excursion_r2 = th.number("excursion_radius_x2_K");
  require_positive("theorem6.excursion_radius_x1_mol_l", x.excursion_r1, "Theorem 6");
  require_positive("theorem6.excursion_radius_x2_K", x.excursion_r2, "Theorem 6");

  const Node list = top.child("controllers");
  if (!list.raw().IsSequence() || list.raw().size() == 0 || list.raw().size() > 4)
    throw InvalidParameter("controllers: must list 1 to 4 of CM-SMC, A-SMC, Huang-ASMC, PC");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.raw().size(); ++i) {
    const std::string p = fmt::format("controllers[{}]", i);
    const std::string n = scalar_text(list.raw()[i], p);
    if (!seen.insert(n).second) throw InvalidParameter(fmt::format("{}: '{}' is listed twice", p, n));
    s.controllers.push_back(read_controller(p, n));
  }
  if (top.has("thesis")) s.thesis = yaml_to_json(root["thesis"], "thesis");
  check_thesis_block(s.thesis, "thesis");
  return s;
}

nlohmann::json cm_smc_parameters(const std::string& path) {
  nlohmann::json parameters = yaml_to_json(load_yaml_file(path), "");
  for (const char* key : {"name", "description", "thesis"}) parameters.erase(key);
  return parameters;
}

double cm_smc_steps(const CmSmcScenario& s) {
  const auto& x = s.experiment;
  return (x.training_min + x.run_min) * 60.0 / x.Ts_s * x.substeps;
}

}  // namespace smcv::analysis
