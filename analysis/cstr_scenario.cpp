#include "analysis/cstr_scenario.hpp"

#include "analysis/yaml_node.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

bool is_cstr_study(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["study"] && root["study"].as<std::string>() == "cstr_filters";
  } catch (const YAML::Exception&) {
    return false;   // load_scenario reports the parse error with its path
  }
}

CstrStudy load_cstr_study(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InvalidParameter(fmt::format("{}: cannot read scenario: {}", path, e.what()));
  }
  const Node top(root, "");
  top.allow({"study", "name", "description", "noise", "training", "budget", "test", "thesis"});
  CstrStudy s;
  s.name = top.text("name");
  if (top.has("description")) s.description = top.text("description");
  auto positive = [](const std::string& field, double v, const char* eq) {
    if (!(v > 0)) throw InvalidParameter(field, v, "must be > 0", eq);
  };
  const Node noise = top.child("noise");
  noise.allow({"sigma_CA_mol_l", "sigma_T_K", "alt_sigma_CA_mol_l"});
  s.sigma_CA = noise.number("sigma_CA_mol_l");
  s.sigma_T = noise.number("sigma_T_K");
  positive("noise.sigma_CA_mol_l", s.sigma_CA, "(3.104): R must be positive definite (3.30)");
  positive("noise.sigma_T_K", s.sigma_T, "(3.104): R must be positive definite (3.30)");
  s.alt_sigma_CA = noise.number_or("alt_sigma_CA_mol_l", 0);

  const Node t = top.child("training");
  t.allow({"models", "variation_percent", "span_min", "seed"});
  s.training_models = static_cast<int>(t.number("models"));
  if (s.training_models < 1 || s.training_models > 10)
    throw InvalidParameter("training.models", s.training_models, "must lie in [1, 10]", "(3.95)");
  s.variation_percent = t.number("variation_percent");
  if (!(s.variation_percent >= 0 && s.variation_percent < 100))
    throw InvalidParameter("training.variation_percent", s.variation_percent, "must lie in [0, 100)", "(3.95)");
  s.training_span_min = t.number("span_min");
  positive("training.span_min", s.training_span_min, "(3.112)");
  s.training_seed = static_cast<unsigned long long>(t.number("seed"));

  const Node b = top.child("budget");
  b.allow({"EKF", "SVSF", "RF", "CA", "report"});
  for (const char* k : {"EKF", "SVSF", "RF", "CA"}) {
    s.budget[k] = static_cast<int>(b.number(k));
    if (s.budget[k] < 1) throw InvalidParameter(std::string("budget.") + k, s.budget[k], "must be >= 1", "(3.96)");
  }
  s.report_budget = static_cast<int>(b.number_or("report", s.report_budget));

  const Node te = top.child("test");
  te.allow({"inputs_K", "span_min", "realizations", "seed"});
  const auto inputs = te.pair("inputs_K");
  s.test_inputs_K = {inputs[0], inputs[1]};
  s.test_span_min = te.number("span_min");
  positive("test.span_min", s.test_span_min, "Section 3.5.2");
  s.realizations = static_cast<int>(te.number("realizations"));
  if (s.realizations < 2) throw InvalidParameter("test.realizations", s.realizations, "must be >= 2", "Table 3.4");
  s.test_seed = static_cast<unsigned long long>(te.number("seed"));
  if (top.has("thesis")) s.thesis = yaml_to_json(root["thesis"]);
  return s;
}

}  // namespace smcv::analysis
