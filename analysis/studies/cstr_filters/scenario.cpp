#include "analysis/studies/cstr_filters/scenario.hpp"

#include <cmath>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

// One fixed parameter set: `filter` names the kind, the other keys its parameters.
CstrStudy::FixedSet read_fixed_set(const Node& n) {
  const std::string filter = n.text("filter");
  CstrStudy::FixedSet f{n.text("name"), {}};
  FilterSetting& s = f.setting;
  if (filter == "EKF") {
    n.allow({"name", "filter", "q11", "q12", "q22"});
    s.kind = FilterKind::kEkf;
    s.ekf = {n.number("q11"), n.number("q12"), n.number("q22")};
  } else if (filter == "SVSF") {
    n.allow({"name", "filter", "phi1", "phi2", "psi1", "psi2"});
    s.kind = FilterKind::kSvsf;
    s.svsf.phi = {n.number("phi1"), n.number("phi2")};
    s.svsf.psi = {n.number("psi1"), n.number("psi2")};
  } else if (filter == "CA") {
    n.allow({"name", "filter", "alpha_bar", "beta_bar", "iota_bar", "eta", "zeta", "psi1", "psi2", "N"});
    s.kind = FilterKind::kCa;
    s.ca = {n.number("alpha_bar"), n.number("beta_bar"), n.number("iota_bar"), n.number("eta"), n.number("zeta"),
            {n.number("psi1"), n.number("psi2")}, static_cast<int>(n.integer("N", -2147483647, 2147483647, "(3.53)"))};
  } else {
    throw InvalidParameter(fmt::format("{}.filter: '{}' must be EKF, SVSF or CA", n.path(), filter));
  }
  for (const auto& h : check(s))
    if (!h.holds) throw InvalidParameter(fmt::format("{} ({}): {} ({})", n.path(), f.name, h.detail, h.equation));
  return f;
}

std::vector<CstrStudy::FixedSet> read_fixed_sets(const Node& list) {
  if (!list.raw().IsSequence()) throw InvalidParameter("evaluate: must be a list of parameter sets");
  std::vector<CstrStudy::FixedSet> out;
  for (std::size_t i = 0; i < list.raw().size(); ++i)
    out.push_back(read_fixed_set(Node(list.raw()[i], fmt::format("evaluate[{}]", i))));
  return out;
}

}  // namespace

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
  require_kind(root, path, "cstr_filters");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "noise", "training", "budget", "test", "evaluate", "thesis"});
  CstrStudy s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  const Node noise = top.child("noise");
  noise.allow({"sigma_CA_mol_l", "sigma_T_K", "alt_sigma_CA_mol_l"});
  s.sigma_CA = noise.number("sigma_CA_mol_l");
  s.sigma_T = noise.number("sigma_T_K");
  require_positive("noise.sigma_CA_mol_l", s.sigma_CA, "(3.104): R must be positive definite (3.30)");
  require_positive("noise.sigma_T_K", s.sigma_T, "(3.104): R must be positive definite (3.30)");
  s.alt_sigma_CA = noise.number_or("alt_sigma_CA_mol_l", 0);

  const Node t = top.child("training");
  t.allow({"models", "variation_percent", "span_min", "seed"});
  s.training_models = static_cast<int>(t.integer("models", 1, 10, "(3.95)"));
  s.variation_percent = t.number("variation_percent");
  if (!(s.variation_percent >= 0 && s.variation_percent < 100))
    throw InvalidParameter("training.variation_percent", s.variation_percent, "must lie in [0, 100)", "(3.95)");
  s.training_span_min = t.number("span_min");
  require_positive("training.span_min", s.training_span_min, "(3.112)");
  s.training_seed = static_cast<unsigned long long>(t.integer("seed", 0, kMaxSeed, "(3.95)"));

  const Node b = top.child("budget");
  b.allow({"EKF", "SVSF", "RF", "CA", "report"});
  for (const char* k : {"EKF", "SVSF", "RF", "CA"}) {
    s.budget[k] = static_cast<int>(b.integer(k, 1, kMaxBudget, "(3.96)"));
  }
  s.report_budget = static_cast<int>(b.integer_or("report", 1, kMaxBudget, s.report_budget, "(3.96)"));

  const Node te = top.child("test");
  te.allow({"inputs_K", "span_min", "realizations", "seed"});
  const auto inputs = te.pair("inputs_K");
  s.test_inputs_K = {inputs[0], inputs[1]};
  s.test_span_min = te.number("span_min");
  require_positive("test.span_min", s.test_span_min, "Section 3.5.2");
  s.realizations = static_cast<int>(te.integer("realizations", 2, 100000, "Table 3.4"));
  s.test_seed = static_cast<unsigned long long>(te.integer("seed", 0, kMaxSeed, "Section 3.5.2"));
  if (top.has("evaluate")) s.evaluate = read_fixed_sets(top.child("evaluate"));
  if (top.has("thesis")) s.thesis = yaml_to_json(root["thesis"], "thesis");
  check_thesis_block(s.thesis, "thesis");
  return s;
}

}  // namespace smcv::analysis
