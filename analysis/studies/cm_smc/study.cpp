#include "analysis/studies/cm_smc/study.hpp"

#include <iostream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/studies/cm_smc/compare.hpp"
#include "analysis/studies/cm_smc/report.hpp"

namespace smcv::analysis {

namespace {

int cmd_compare(const CompareArgs& o) {
  const CmSmcScenario s = load_cm_smc_scenario(o.scenario);
  require_steps("timing (training_min + run_min) * 60 / Ts_s * substeps", cm_smc_steps(s), o.max_steps);
  const auto runs = run_cstr_controllers(s.experiment, s.controllers, o.threads);
  const nlohmann::json j = cm_smc_json(s, o.scenario, runs);
  if (!o.json.empty()) write_json(j, o.json);
  const int code = cm_smc_exit_code(j);
  if (o.json == "-") return code;
  std::cout << fmt::format("{}: {} controllers, units {} and {} (thesis: {})\n", s.name, runs.size(),
                           j["units"]["concentration"].get<std::string>(), j["units"]["time"].get<std::string>(),
                           j["thesis_reference"]["status"].get<std::string>());
  for (const auto& c : j["controllers"]) {
    const std::string e_unit = j["units"]["concentration"].get<std::string>() == "mol/l" ? "(mol/l)^2" : "(mol/m3)^2";
    std::cout << fmt::format("  {:<12} mean e^2 {:.6g} {}  mean u^2 {:.6g} K^2  switchings {} ({} on the fine grid){}\n",
                             c["name"].get<std::string>(), c["mean_e2"].get<double>(), e_unit, c["mean_u2"].get<double>(),
                             c["switchings"].get<int>(), c["switchings_fine"].get<int>(),
                             thesis_text(c["thesis"], {{"int_e2", "e^2", ""}, {"int_u2", "u^2", "K^2"}}));
    if (c.contains("theorem6")) {
      const auto& e = c["theorem6"];
      std::cout << fmt::format("    Theorem 6: {} excursions, {} checked, {} held, {} violated, {} left their box, "
                               "{} without a bound, {} restarted by a reference step\n",
                               e["total"].get<int>(), e["checked"].get<int>(), e["held"].get<int>(),
                               e["violated"].get<int>(), e["left_box"].get<int>(), e["not_certified"].get<int>(),
                               e["ended_by_step"].get<int>());
    }
  }
  return code;
}

}  // namespace

Study cm_smc_study() {
  Study s;
  s.kind = "cm_smc";
  s.schema = cm_smc_schema;
  s.validate = [](const std::string& path, long long max_steps) {
    require_steps("timing (training_min + run_min) * 60 / Ts_s * substeps", cm_smc_steps(load_cm_smc_scenario(path)), max_steps);
  };
  s.title = "Chapter 4, Section 4.2: chattering-mitigated SMC, A-SMC, Huang and PC on the CSTR";
  s.builtin_scenarios = {"cstr_cm_smc.yaml"};
  s.compare = cmd_compare;
  s.report_section = [](const std::string& path, const ReportContext& c, int& exit_code) {
    return cm_smc_section(path, c.progress, c.fig_dir, c.max_steps, exit_code);
  };
  s.report_document = cm_smc_document;
  return s;
}

}  // namespace smcv::analysis
