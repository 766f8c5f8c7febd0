#include "analysis/studies/cstr_filters/study.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/studies/cstr_filters/report.hpp"
#include "analysis/studies/cstr_filters/filter_tuning.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

// Below this many evaluations per filter and model ISRES (population 20 (n + 1), n <= 7) has run only a
// few generations: the result is a smoke test, not a tuning.
constexpr int kConvergedBudget = 1000;

// One filter run: the training span or a test step, in samples of Ts = 0.1 s (the model runs in minutes).
void require_work(const CstrStudy& st, long long max_steps) {
  require_steps(fmt::format("training.span_min = {} / test.span_min = {} at Ts = 0.1 s", st.training_span_min,
                            st.test_span_min),
                std::max(st.training_span_min, st.test_span_min) * 600, max_steps);
}

int cmd_tune(const TuneArgs& o) {
  if (o.budget && *o.budget < 1)
    throw core::InvalidParameter("--budget", *o.budget, "must be >= 1 (leave it out for the scenario's budgets)",
                                 "(3.96)");
  if (o.threads < 1) throw core::InvalidParameter("--threads", o.threads, "must be >= 1", "training");
  if (o.noise_reading != "stated" && o.noise_reading != "alt")
    throw core::InvalidParameter(fmt::format("--noise-reading '{}': must be stated or alt", o.noise_reading));
  const auto loaded = load_cstr_study(o.scenario);
  require_work(loaded, o.max_steps);
  const auto study = o.noise_reading == "alt" ? with_alt_reading(loaded) : loaded;
  const std::string own = fmt::format("EKF {}, SVSF {}, RF {}, CA {}", study.budget.at("EKF"), study.budget.at("SVSF"),
                                      study.budget.at("RF"), study.budget.at("CA"));
  if (!o.budget) {
    if (o.progress) std::cerr << "tune: the scenario's budgets per training model: " << own << "\n";
  } else if (*o.budget < kConvergedBudget) {
    std::cerr << fmt::format("tune: warning: --budget {} is below {} evaluations: the tuning is far from converged "
                             "(the scenario's own counts: {})\n", *o.budget, kConvergedBudget, own);
  }
  const auto r = run_study(study, o.budget.value_or(0), o.threads, o.progress);
  auto j = study_json(study, r);
  j["thesis_reference"] = thesis_reference(study.thesis, cstr_parameters(o.scenario)).summary();
  if (!o.json.empty()) write_json(j, o.json);
  int code = 0;
  for (const auto& failure : study_check_failures(j["training"])) {
    std::cerr << "smcverify: " << failure << "\n";
    code = 1;
  }
  if (o.json == "-") return code;
  std::cout << "training (J = mean ||x - x^||^2 over the 60 min training run):\n";
  for (const auto& t : j["training"])
    std::cout << fmt::format("  {:>4} {:<5} J {:<12.6g} {:>6} evaluations {:>8.2f} s  {}\n",
                             t["training"].get<std::string>(), t["filter"].get<std::string>(), t["J"].get<double>(),
                             t["evaluations"].get<int>(), t["seconds"].get<double>(), t["parameters"].dump());
  std::cout << "test (c_error (3.115), mean / variance over the realizations):\n";
  for (const auto& t : j["test"])
    std::cout << fmt::format("  u = {:+} K {:>4} {:<5} {:.6g} / {:.3g}\n", t["input"].get<double>(),
                             t["training"].is_null() ? "-" : t["training"].get<std::string>(),
                             t["filter"].get<std::string>(), t["c_error_mean"].get<double>(),
                             t["c_error_var"].get<double>());
  return code;
}

}  // namespace

Study cstr_filters_study() {
  Study s;
  s.kind = "cstr_filters";
  s.schema = cstr_filters_schema;
  s.validate = [](const std::string& path, long long max_steps) {
    const CstrStudy s = load_cstr_study(path);
    require_work(s, max_steps);
    if (s.alt_sigma_CA > 0) with_alt_reading(s);
  };
  s.title = "Chapter 3: SVSF, EKF and the combined filter on the CSTR";
  s.builtin_scenarios = {"cstr_filters.yaml"};
  s.tune = cmd_tune;
  s.report_section = [](const std::string& path, const ReportContext& c, int&) {
    require_work(load_cstr_study(path), c.max_steps);
    return cstr_section(path, c.progress, c.fig_dir);
  };
  s.report_document = cstr_document;
  return s;
}

}  // namespace smcv::analysis
