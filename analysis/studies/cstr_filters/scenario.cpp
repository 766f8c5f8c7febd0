#include "analysis/studies/cstr_filters/scenario.hpp"

#include <cmath>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

// One fixed parameter set: `filter` names the kind, the other keys its parameters.
CstrStudy::FixedSet read_fixed_set(const schema::Reader& n) {
  const std::string filter = n.text("filter");
  CstrStudy::FixedSet f{n.text("name"), {}};
  FilterSetting& s = f.setting;
  if (filter == "EKF") {
    s.kind = FilterKind::kEkf;
    s.ekf = {n.number("q11"), n.number("q12"), n.number("q22")};
  } else if (filter == "SVSF") {
    s.kind = FilterKind::kSvsf;
    s.svsf.phi = {n.number("phi1"), n.number("phi2")};
    s.svsf.psi = {n.number("psi1"), n.number("psi2")};
  } else {
    s.kind = FilterKind::kCa;
    s.ca = {n.number("alpha_bar"), n.number("beta_bar"), n.number("iota_bar"), n.number("eta"), n.number("zeta"),
            {n.number("psi1"), n.number("psi2")}, static_cast<int>(n.integer("N"))};
  }
  n.done();
  for (const auto& h : check(s))
    if (!h.holds) throw InvalidParameter(fmt::format("{} ({}): {} ({})", n.path(), f.name, h.detail, h.equation));
  return f;
}

}  // namespace

const schema::Section& cstr_filters_schema() {
  using namespace schema;
  static const Section noise{"the measurement noise of the CSTR", {
      number("sigma_CA_mol_l", "mol/l", "standard deviation of the concentration measurement, R positive definite (3.30)", "(3.104)").above(0),
      number("sigma_T_K", "K", "standard deviation of the temperature measurement, R positive definite (3.30)", "(3.104)").above(0),
      number("alt_sigma_CA_mol_l", "mol/l", "the alternative reading of sigma_CA (--noise-reading alt; 0: none)", "(3.104)")
          .at_least(0).optional(0)}};
  static const Section training{"the training models the filters are tuned on", {
      integer("models", 1, 10, "training models", "(3.95)"),
      number("variation_percent", "%", "parameter variation of the training models", "(3.95)").at_least(0).below(100),
      number("span_min", "min", "length of each training run", "(3.112)").above(0),
      integer("seed", 0, kMaxSeed, "seed of the training models and their noise", "(3.95)")}};
  static const Section budget{"evaluations of the tuning objective per training model", {
      integer("EKF", 1, kMaxBudget, "the EKF's budget", "(3.96)"),
      integer("SVSF", 1, kMaxBudget, "the SVSF's budget", "(3.96)"),
      integer("RF", 1, kMaxBudget, "the reformulated SVSF's budget (the CA search's start, Theorem 5)", "(3.96)"),
      integer("CA", 1, kMaxBudget, "the combined filter's budget", "(3.96)"),
      integer("report", 1, kMaxBudget, "per filter and model in `smcverify report`", "(3.96)").optional(300)}};
  static const Section test{"the test of the tuned filters", {
      numbers("inputs_K", 2, 2, "K", "the test's input steps", "Section 3.5.2").of("first, second"),
      number("span_min", "min", "length of each test run", "Section 3.5.2").above(0),
      integer("realizations", 2, 100000, "noise realizations per filter", "Table 3.4"),
      integer("seed", 0, kMaxSeed, "seed of the test noise", "Section 3.5.2")}};
  static const Section fixed{"a fixed parameter set, checked against its filter's domain and run through the test", {
      text("name", "names the set in the report"),
      choice("filter", {"EKF", "SVSF", "CA"}, "the filter", "Chapter 3"),
      number("q11", "", "process noise covariance Q(1,1)", "(3.111)").when({"EKF"}),
      number("q12", "", "process noise covariance Q(1,2)", "(3.111)").when({"EKF"}).rule("Q positive semi-definite"),
      number("q22", "", "process noise covariance Q(2,2)", "(3.111)").when({"EKF"}),
      number("phi1", "", "SVSF convergence rate of state 1", "(3.9)").at_least(0).below(1).when({"SVSF"}),
      number("phi2", "", "SVSF convergence rate of state 2", "(3.9)").at_least(0).below(1).when({"SVSF"}),
      number("psi1", "", "smoothing boundary layer width of state 1", "(3.17), (3.84)").above(0).when({"SVSF", "CA"}),
      number("psi2", "", "smoothing boundary layer width of state 2", "(3.17), (3.84)").above(0).when({"SVSF", "CA"}),
      number("alpha_bar", "", "the combined filter's alpha_bar", "(3.64)").above(0).rule("alpha_bar + beta_bar < 1")
          .when({"CA"}),
      number("beta_bar", "", "the combined filter's beta_bar", "(3.64)").above(0).when({"CA"}),
      number("iota_bar", "", "the combined filter's iota_bar", "(3.75)").at_least(0).at_most(1).when({"CA"}),
      number("eta", "", "the combined filter's eta", "(3.66)").above(0).at_most(1).when({"CA"}),
      number("zeta", "", "the combined filter's zeta", "(3.57)").at_least(0).at_most(1).when({"CA"}),
      integer("N", 1, 2147483647, "the combined filter's window N", "(3.53)").when({"CA"})},
      "filter", {"alpha_bar + beta_bar < 1 (3.64)", "Q = [[q11, q12], [q12, q22]] positive semi-definite (3.111)"}};
  static const Section top = top_level("cstr_filters", "Chapter 3: EKF, SVSF and the combined SVSF/Kalman filter tuned "
                                       "on training models of the CSTR, then tested", {
      section("noise", noise, "the measurement noise (3.104)"),
      section("training", training, "the training models (3.95)"),
      section("budget", budget, "the tuning budgets (3.96)"),
      section("test", test, "the test (Section 3.5.2)"),
      section_list("evaluate", fixed, 0, 1000, "fixed parameter sets run through the same test").optional("none"),
      free("thesis", "the thesis's printed values, shown beside the suite's").optional("none")});
  return top;
}

CstrStudy with_alt_reading(const CstrStudy& s) {
  if (!(s.alt_sigma_CA > 0))
    throw InvalidParameter("noise.alt_sigma_CA_mol_l: --noise-reading alt needs a positive alternative sigma_CA");
  CstrStudy a = s;
  a.sigma_CA = s.alt_sigma_CA;
  a.alt_sigma_CA = 0;
  return a;
}

CstrStudy load_cstr_study(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "cstr_filters", cstr_filters_schema());
  CstrStudy s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  const auto noise = top.child("noise");
  s.sigma_CA = noise.number("sigma_CA_mol_l");
  s.sigma_T = noise.number("sigma_T_K");
  s.alt_sigma_CA = noise.number("alt_sigma_CA_mol_l");
  noise.done();

  const auto t = top.child("training");
  s.training_models = static_cast<int>(t.integer("models"));
  s.variation_percent = t.number("variation_percent");
  s.training_span_min = t.number("span_min");
  s.training_seed = static_cast<unsigned long long>(t.integer("seed"));
  t.done();

  const auto b = top.child("budget");
  for (const char* k : {"EKF", "SVSF", "RF", "CA"}) s.budget[k] = static_cast<int>(b.integer(k));
  s.report_budget = static_cast<int>(b.integer("report"));
  b.done();

  const auto te = top.child("test");
  const auto inputs = te.pair("inputs_K");
  s.test_inputs_K = {inputs[0], inputs[1]};
  s.test_span_min = te.number("span_min");
  s.realizations = static_cast<int>(te.integer("realizations"));
  s.test_seed = static_cast<unsigned long long>(te.integer("seed"));
  te.done();
  if (top.has("evaluate"))
    for (const auto& e : top.items("evaluate")) s.evaluate.push_back(read_fixed_set(e));
  s.thesis = top.free("thesis");
  check_thesis_block(s.thesis, "thesis");
  top.done();
  return s;
}

}  // namespace smcv::analysis
