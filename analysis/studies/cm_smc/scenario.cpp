#include "analysis/studies/cm_smc/scenario.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/studies/model_free/scenario.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

// A name the declaration allows (cm_smc_schema's `controllers`).
CstrController read_controller(const std::string& name) {
  if (name == "CM-SMC") return CstrController::kCmSmc;
  if (name == "A-SMC") return CstrController::kAsmc;
  if (name == "Huang-ASMC") return CstrController::kHuang;
  return CstrController::kPredictive;
}

}  // namespace

std::string display_name(const CstrExperiment& x, CstrController c) {
  return c == CstrController::kPredictive ? fmt::format("PC np={}", x.pc.np) : controller_name(c);
}

const schema::Section& cm_smc_schema() {
  using namespace schema;
  static const Section plant{"the CSTR of Table 3.1 and its start", {
      choice("parameters", {"nominal", "real"}, "which column of Table 3.1 the plant runs with", "Table 3.1"),
      numbers("x0", 2, 2, "", "the start: CA(t0) [mol/l], T(t0) [K]", "(4.93)").above(0).of("CA [mol/l], T [K]")}};
  static const Section identification{"the local model's regressor (both outputs, one input) and the identifier's weights",
                                      identifier_fields()};
  static const Section units{"the units the controllers see (the plant runs in mol/l and minutes)", {
      choice("concentration", {"mol/l", "mol/m3"}, "concentration unit of the controllers' error", "Table 4.3"),
      choice("time", {"min", "s"}, "time unit of the controllers' rates and gains", "Table 4.3")}};
  static const Section predictive = [] {
    Section s{"the predictive controller on the identified model; u_max_K is every controller's input limit", {
        horizon_field("np", "prediction horizon"), horizon_field("nc", "control horizon")}};
    for (auto& f : qp_fields()) s.fields.push_back(std::move(f));
    s.fields.push_back(number("u_max_K", "K", "the input limit |Delta Tc| <= u_max of every controller", "(4.76)").above(0));
    s.fields.push_back(choice("reference", {"current", "next"}, "z_ref,k in the augmented state (as printed) or z_ref,k+1",
                              "(4.36)"));
    return s;
  }();
  static const Section cm{"the chattering-mitigated SMC (Algorithm 1)", {
      number("psi", "", "the layer where the gain adapts: eta = ((psi - |sigma|) / psi)^p", "Algorithm 1").above(0),
      number("p", "", "exponent of eta", "(4.67), (4.69)").above(0),
      number("xi", "", "the gain's decay rate mu = xi |sigma|", "(4.68), (4.70)").above(0),
      number("kappa", "", "the gain's growth rate", "(4.66)").above(0),
      number("k0", "K", "the gain k(t0)", "Algorithm 1").above(0)}};
  static const Section asmc{"Plestan et al.'s adaptive SMC (Appendix C)", {
      number("eps1", "", "the adaptation's layer eps1", "Algorithm 5").above(0),
      number("k1bar", "", "adaptation gain k1bar", "Algorithm 5").above(0),
      number("k3bar", "", "adaptation gain k3bar", "Algorithm 5").above(0),
      number("tau1", "", "the filter time constant tau1", "Algorithm 5").above(0),
      number("k0", "K", "the gain k(t0)", "Algorithm 5").above(0),
      number("gamma0", "", "gamma1(t0)", "Algorithm 5")}};
  static const Section huang{"Huang's adaptation without reset", {
      number("kappa", "", "the gain's growth rate", "(4.66)").above(0),
      number("k0", "K", "the gain k(t0)", "(2.147)").above(0)}};
  static const Section sliding{"the sliding variable of every SMC", {
      number("lambda", "", "sigma = e' + lambda e, per the controllers' time unit", "(4.82)").above(0)}};
  static const Section timing{"sampling and horizons", {
      number("Ts_s", "s", "sampling time of the identifier and the predictive controller", "(4.63)").above(0),
      integer("substeps", 1, 100000, "the SMC's fine steps per Ts (RK4 for the plant)", "(4.62)-(4.63)"),
      number("training_min", "min", "length of the training before the run", "(4.95)").at_least(0),
      number("run_min", "min", "length of the controlled run", "(4.94)").above(0)}};
  static const Section training{"the training input: sines whose period and amplitude are drawn per segment", {
      number("segment_s", "s", "length of one segment", "(4.95)").above(0),
      range("period_range_s", "s", "the sines' period range (omega = 2 pi / period)", "(4.95)").above(0),
      range("amplitude_range_K", "K", "the sines' amplitude range", "(4.95)"),
      integer("seed", 0, kMaxSeed, "seed of the drawn periods and amplitudes", "(4.95)")}};
  static const Section step{"one reference step", {
      number("until_min", "min", "the step lasts until this time", "(4.94)").rule("> the previous step's"),
      number("value_mol_l", "mol/l", "the reference z_ref (> 0 keeps x1 > 0)", "(4.93)").above(0)}};
  static const Section theorem6{"Theorem 6's return-time bound: the operating box and its enclosures", {
      range("box_x1_mol_l", "mol/l", "the operating box in CA", "(4.87), (4.93)"),
      range("box_x2_K", "K", "the operating box in T", "(4.87), (4.93)"),
      integer("cells", 1, 256, "the enclosures' sub-boxes per axis", "Theorem 6"),
      number("excursion_radius_x1_mol_l", "mol/l", "an excursion's box around its start in CA", "Theorem 6").above(0),
      number("excursion_radius_x2_K", "K", "an excursion's box around its start in T", "Theorem 6").above(0)}};
  static const Section top = top_level("cm_smc", "Chapter 4, Section 4.2: the chattering-mitigated SMC against "
                                       "Plestan's A-SMC, Huang's adaptation and the predictive controller on the CSTR", {
      section("plant", plant, "the plant"),
      section("identification", identification, "the identifier (4.5)-(4.17)"),
      section("predictive", predictive, "the predictive controller (4.29)-(4.40)"),
      section("cm_smc", cm, "Algorithm 1"),
      section("a_smc", asmc, "Appendix C"),
      section("huang", huang, "Huang's adaptation"),
      section("sliding", sliding, "the sliding variable (4.82)"),
      section("units", units, "the controllers' units"),
      section("timing", timing, "sampling and horizons"),
      section("training", training, "the training input (4.95)"),
      section_list("references", step, 1, 1000, "the reference steps (4.94); the last must cover the run"),
      section("theorem6", theorem6, "Theorem 6"),
      choice_list("controllers", {"CM-SMC", "A-SMC", "Huang-ASMC", "PC"}, 1, 4, "the controllers compared", "Table 4.3"),
      free("thesis", "the thesis's printed values, shown beside the suite's").optional("none")});
  return top;
}

CmSmcScenario load_cm_smc_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "cm_smc", cm_smc_schema());
  CmSmcScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  CstrExperiment& x = s.experiment;

  const auto plant = top.child("plant");
  x.plant = plant.text("parameters") == "nominal" ? plants::cstr_nominal() : plants::cstr_real();
  const auto x0 = plant.pair("x0");
  x.x0 = {x0[0], x0[1]};
  plant.done();

  const auto id = top.child("identification");
  x.shape = {2, 1, static_cast<int>(id.integer("ny")), static_cast<int>(id.integer("nu"))};
  require_hypotheses_at("identification", plants::check(x.shape));
  x.kalman = {id.number("alpha"), id.number("beta"), id.number("P0"), id.number("zeta0")};
  id.done();
  require_hypotheses_at("identification", estimators::check(x.kalman));

  const auto u = top.child("units");
  x.concentration_scale = u.text("concentration") == "mol/l" ? 1 : 1000;
  x.controller_time_unit_s = u.text("time") == "min" ? 60 : 1;
  u.done();

  const auto pr = top.child("predictive");
  x.pc.np = static_cast<int>(pr.integer("np"));
  x.pc.nc = static_cast<int>(pr.integer("nc"));
  x.pc.L = (Eigen::MatrixXd(1, 2) << 1, 0).finished();   // z = x1 (4.78)
  const double u_max = pr.number("u_max_K");
  x.pc.Q_cont = Eigen::MatrixXd::Constant(1, 1, pr.number("Q_cont"));
  x.pc.R_cont = Eigen::MatrixXd::Constant(1, 1, pr.number("R_cont"));
  x.pc.u_min = Eigen::VectorXd::Constant(1, -u_max);
  x.pc.u_max = Eigen::VectorXd::Constant(1, u_max);
  x.pc.fallback_u = Eigen::VectorXd::Zero(1);
  x.pc.algorithm = *controllers::qp_algorithm_named(pr.text("solver"));
  x.pc.tolerance = pr.number("tolerance");
  x.pc_ahead = pr.text("reference") == "current" ? 0 : 1;
  pr.done();
  require_hypotheses_at("predictive", controllers::check(x.pc, x.shape));

  const auto cm = top.child("cm_smc");
  x.cm = {cm.number("psi"), cm.number("p"), cm.number("xi"), cm.number("kappa"), cm.number("k0"), u_max};
  cm.done();
  require_hypotheses_at("cm_smc", controllers::check(x.cm));
  const auto a = top.child("a_smc");
  x.asmc = {a.number("eps1"), a.number("k1bar"), a.number("k3bar"), a.number("tau1"), a.number("k0"),
            a.number("gamma0"), u_max};
  a.done();
  require_hypotheses_at("a_smc", controllers::check(x.asmc));
  const auto hu = top.child("huang");
  x.huang = {hu.number("kappa"), hu.number("k0"), u_max};
  hu.done();
  require_hypotheses_at("huang", controllers::check(x.huang));
  const auto sl = top.child("sliding");
  x.lambda = sl.number("lambda");
  sl.done();

  const auto t = top.child("timing");
  x.Ts_s = t.number("Ts_s");
  x.substeps = static_cast<int>(t.integer("substeps"));
  x.training_min = t.number("training_min");
  x.run_min = t.number("run_min");
  t.done();

  const auto tr = top.child("training");
  x.training.segment_s = tr.number("segment_s");
  const Range period = tr.range("period_range_s"), amp = tr.range("amplitude_range_K");
  x.training.omega_lo = 2 * std::numbers::pi / period[1];
  x.training.omega_hi = 2 * std::numbers::pi / period[0];
  x.training.A_lo = amp[0];
  x.training.A_hi = amp[1];
  x.training.seed = static_cast<unsigned long long>(tr.integer("seed"));
  tr.done();

  double last = 0;
  for (const auto& r : top.items("references")) {
    ReferenceStep step{r.number("until_min"), r.number("value_mol_l")};
    if (!(step.until_min > last)) r.fail("until_min", step.until_min, fmt::format("exceed the previous step's {} min", last));
    last = step.until_min;
    x.references.push_back(step);
    r.done();
  }
  if (last < x.run_min)
    throw InvalidParameter(fmt::format("references: the last step ends at until_min = {} min, before the run's end "
                                       "(timing.run_min = {} min) (4.94)", last, x.run_min));

  const auto th = top.child("theorem6");
  const Range b1 = th.range("box_x1_mol_l"), b2 = th.range("box_x2_K");
  x.box = {b1[0], b1[1], b2[0], b2[1]};
  require_hypotheses_at("theorem6", proofs_check::check(x.box));
  x.box_cells = static_cast<int>(th.integer("cells"));
  x.excursion_r1 = th.number("excursion_radius_x1_mol_l");
  x.excursion_r2 = th.number("excursion_radius_x2_K");
  th.done();

  for (const auto& name : top.choice_list("controllers")) s.controllers.push_back(read_controller(name));
  s.thesis = top.free("thesis");
  check_thesis_block(s.thesis, "thesis");
  top.done();
  return s;
}

nlohmann::json cm_smc_parameters(const std::string& path) {
  nlohmann::json parameters = yaml_to_json(load_yaml_file(path), "");
  for (const char* key : {"name", "description", "thesis"}) parameters.erase(key);
  return parameters;
}

nlohmann::json cm_smc_row_parameters(const nlohmann::json& parameters, CstrController c) {
  nlohmann::json p = parameters;
  p.erase("controllers");
  p.erase("theorem6");   // Theorem 6's enclosures, not the table's rows
  const std::pair<CstrController, const char*> own[] = {
      {CstrController::kCmSmc, "cm_smc"}, {CstrController::kAsmc, "a_smc"}, {CstrController::kHuang, "huang"}};
  for (const auto& [controller, block] : own)
    if (controller != c) p.erase(block);
  if (c != CstrController::kPredictive && p.contains("predictive"))   // the input limit is every controller's
    p["predictive"] = {{"u_max_K", p["predictive"].value("u_max_K", nlohmann::json())}};
  return p;
}

double cm_smc_steps(const CmSmcScenario& s) {
  const auto& x = s.experiment;
  return (x.training_min + x.run_min) * 60.0 / x.Ts_s * x.substeps;
}

}  // namespace smcv::analysis
