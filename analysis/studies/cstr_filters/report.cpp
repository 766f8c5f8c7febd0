#include "analysis/studies/cstr_filters/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/common/section_claims.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/common/yaml_node.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/cstr_filters/filter_tuning.hpp"
#include "core/random.hpp"
#include "proofs_check/filters/filter_theorems.hpp"

namespace smcv::analysis {

namespace {

const FilterSetting& tuned(const StudyResult& r, FilterKind kind) {
  for (const auto& t : r.training)
    if (t.training == 0 && t.kind == kind) return t.best;
  throw std::runtime_error("filter theorem checks: no tuned filter for training model I");
}

// Theorems 1-4 on the study's own setting: the real CSTR under the first test input, the nominal
// model in the filters, the parameters tuned on training model I. Rows {theorem, check, measured, holds}.
json theorem_checks(const CstrStudy& st, const StudyResult& r) {
  proofs_check::FilterTheoremSetting setting;
  setting.nominal = plants::cstr_nominal();
  setting.R = st.R();
  const std::vector<double> u(static_cast<std::size_t>(std::lround(st.test_span_min * 600)) + 1,
                              st.test_inputs_K.front());
  core::Rng rng = core::make_rng(core::mix_seed(st.test_seed, 0), 0);
  setting.data = plants::simulate_cstr(plants::cstr_real(), u, setting.R, rng);
  setting.rf_psi = tuned(r, FilterKind::kRf).svsf.psi;
  setting.ekf = tuned(r, FilterKind::kEkf).ekf;
  setting.ca = tuned(r, FilterKind::kCa).ca;
  setting.seed = st.test_seed;
  json rows = json::array();
  for (const auto& c : proofs_check::filter_theorem_checks(setting))
    rows.push_back({{"theorem", c.theorem}, {"check", c.check}, {"measured", c.measured}, {"holds", c.holds}});
  return rows;
}

// The thesis's value at table[filter][key][j], or null.
json thesis_at(const json& table, const std::string& filter, const std::string& key, int j) {
  if (!table.is_object() || !table.contains(filter)) return nullptr;
  const json& f = table[filter];
  if (!f.contains(key) || !f[key].is_array() || static_cast<int>(f[key].size()) <= j) return nullptr;
  return f[key][static_cast<std::size_t>(j)];
}

// Figures like Figs. 3.3-3.4: one realization of a step on the real plant, true states,
// measurements and the estimates of the filters with the parameters that tested best.
json figures(const CstrStudy& st, const StudyResult& r, const fs::path& dir) {
  json figs = json::object();
  const core::Mat2 R = st.R();
  for (std::size_t i = 0; i < st.test_inputs_K.size(); ++i) {
    const double input = st.test_inputs_K[i];
    const std::vector<double> u(static_cast<std::size_t>(std::lround(st.test_span_min * 600)) + 1, input);
    core::Rng rng = core::make_rng(core::mix_seed(st.test_seed, i), 0);   // realization 0 of the test
    const plants::CstrDataset d = plants::simulate_cstr(plants::cstr_real(), u, R, rng);
    std::vector<std::vector<core::Vec2>> est;
    std::vector<std::string> names;
    for (FilterKind k : {FilterKind::kEkf, FilterKind::kSvsf, FilterKind::kCa}) {
      const TestResult* best = nullptr;
      for (const auto& t : r.test)
        if (t.input_K == input && t.training >= 0 && t.filter == to_string(k) && (!best || t.mean < best->mean)) best = &t;
      for (const auto& t : r.training)
        if (t.training == best->training && t.kind == k) {
          est.emplace_back();
          filter_cost(t.best, d, plants::cstr_nominal(), R, true, &est.back());
          names.push_back(fmt::format("{} (training {})", to_string(k), training_name(t.training)));
        }
    }
    for (int s = 0; s < 2; ++s) {
      // The estimation errors on a log axis, against the measurement's own error.
      std::vector<Series> errors{{"measurement y - x", "l lc rgb '#bbbbbb'", {}, {}}};
      for (std::size_t e = 0; e < est.size(); ++e) errors.push_back({names[e], "l lw 1.5", {}, {}});
      for (std::size_t k = 0; k < d.u.size(); ++k) {
        const double tk = k * 0.1 / 60;
        errors[0].x.push_back(tk);
        errors[0].y.push_back(std::abs(d.y[k](s) - d.x[k](s)));
        for (std::size_t e = 0; e < est.size(); ++e) {
          errors[e + 1].x.push_back(tk);
          errors[e + 1].y.push_back(std::abs(est[e][k](s) - d.x[k](s)));
        }
      }
      const std::string stem = fmt::format("cstr_step_{}_{}_error", i, s);
      figs[fmt::format("step{}_{}_error", i, s == 0 ? "CA" : "T")] = plot(dir, stem, fmt::format(
          "set title 'Step u = {:+} K on the real CSTR: estimation error of {} (the states of Figs. 3.3-3.4)'\nset xlabel 't [min]'\nset ylabel '|error| [{}]'\n"
          "set logscale y\nset format y '10^{{%L}}'\nset key below\nplot {}\n", input, s == 0 ? "C_A" : "T",
          s == 0 ? "mol/l" : "K", series_data(dir, stem + ".dat", errors, 1e-9)));
    }
  }
  return figs;
}

}  // namespace

json cstr_parameters(const std::string& path) {
  json parameters = yaml_to_json(load_yaml_file(path), "");
  for (const char* key : {"name", "description", "thesis"}) parameters.erase(key);
  return parameters;
}

json cstr_section(const std::string& path, bool progress, const fs::path& fig_dir) {
  const CstrStudy stated = load_cstr_study(path);
  json sec = {{"kind", "cstr_filters"}, {"scenario", stated.name}, {"description", stated.description}, {"cstr_section", true}};
  const json parameters = cstr_parameters(path);
  sec["parameters"] = parameters;
  sec["thesis_reference"] = thesis_reference(stated.thesis, parameters).summary();
  if (progress) std::cerr << "report: " << stated.name << " (stated noise reading)\n";
  const StudyResult a = run_study(stated, stated.report_budget, 2, progress);
  sec["stated"] = study_json(stated, a);
  sec["theorems"] = theorem_checks(stated, a);
  if (stated.alt_sigma_CA > 0) {
    const CstrStudy alt = with_alt_reading(stated);
    if (progress) std::cerr << "report: " << stated.name << " (alternative noise reading)\n";
    sec["alt"] = study_json(alt, run_study(alt, stated.report_budget, 2, progress));
  }
  sec["budget"] = stated.report_budget;
  std::vector<SectionClaim> claims;
  for (const auto& t : sec["theorems"]) {
    const bool holds = t["holds"].get<bool>();
    claims.push_back(decided_claim("Theorem " + t["theorem"].get<std::string>() + ": " + t["check"].get<std::string>(), "",
                                   holds ? core::ClaimOutcome::kHolds : core::ClaimOutcome::kExceeded, t["measured"].get<std::string>(),
                                   fmt::format("1 run, test seed {}", stated.test_seed)));
  }
  for (const char* reading : {"stated", "alt"}) {
    if (!sec.contains(reading)) continue;
    // Theorem 5: the combined filter's search starts at the RF filter ((3.100)); every cost is finite.
    const std::vector<std::string> failures = study_check_failures(sec[reading]["training"]);
    std::string measured = failures.empty() ? "every training cost finite, the CA start reproduces J_RF" : failures.front();
    if (failures.size() > 1) measured += fmt::format(" (and {} more)", failures.size() - 1);
    claims.push_back(decided_claim(fmt::format("Theorem 5 ({} noise reading): the combined filter's start is the reformulated SVSF", reading),
                                   "(3.100)", failures.empty() ? core::ClaimOutcome::kHolds : core::ClaimOutcome::kExceeded, measured,
                                   fmt::format("{} training rows, training seed {}", sec[reading]["training"].size(), stated.training_seed)));
  }
  sec["claims"] = section_claims_json(claims);
  sec["figures"] = figures(stated, a, fig_dir);
  return sec;
}

void cstr_document(const json& sec, Document& doc) {
  const json& th = sec["stated"]["thesis"];
  // The thesis's values, or the reason they are not compared (thesis_reference.hpp).
  const bool applies = sec["thesis_reference"]["applies"].get<bool>();
  const std::string status = sec["thesis_reference"]["status"];
  auto tcell = [&](const json& v) { return applies ? fmt_num(v) : status; };
  const bool has_alt = sec.contains("alt");
  parameters_table(doc, sec["parameters"], sec["thesis_reference"]);
  doc.paragraph(fmt::format(
      "Time unit: {}. Training: {} evaluations per filter and training model (the report's budget; "
      "smcverify tune uses Table 3.2's counts), NLopt ISRES. J is the mean over the 36 000 training "
      "samples of ||x - x^||^2 (3.96). Two readings of sigma_CA: stated ({} mol/l, (3.104)) and "
      "alternative ({} mol/l).",
      sec["stated"]["time_unit"].get<std::string>(), sec["budget"].get<int>(),
      fmt_num(sec["stated"]["noise"]["sigma_CA_mol_l"]),
      has_alt ? fmt_num(sec["alt"]["noise"]["sigma_CA_mol_l"]) : std::string("-")));
  doc.paragraph(fmt::format("Training draws of (3.95) rejected because their Euler trajectory diverged: {}.",
                            sec["stated"]["rejected_training_draws"].get<int>()));

  doc.paragraph("Theorems 1-4 on the CSTR (real plant, +5 K step, nominal model, the tuned parameters of training model I):");
  doc.table({"theorem", "check", "measured", "holds"});
  for (const auto& t : sec["theorems"]) doc.row({t["theorem"], t["check"], t["measured"], t["holds"].get<bool>() ? "yes" : "NO"});
  // Table 3.2
  doc.paragraph("Table 3.2 analog (training):");
  doc.table({"training", "filter", "J stated", "J alternative", "thesis J", "evaluations", "seconds", "thesis evaluations", "thesis minutes"});
  for (std::size_t i = 0; i < sec["stated"]["training"].size(); ++i) {
    const json& t = sec["stated"]["training"][i];
    const std::string filter = t["filter"];
    int j = 0;
    while (j < 10 && training_name(j) != t["training"].get<std::string>()) ++j;
    doc.row({t["training"], filter, fmt_num(t["J"]), has_alt ? fmt_num(sec["alt"]["training"][i]["J"]) : "-",
             tcell(thesis_at(th["table_3_2"], filter, "J", j)), std::to_string(t["evaluations"].get<int>()),
             fmt::format("{:.2f}", t["seconds"].get<double>()), tcell(thesis_at(th["table_3_2"], filter, "evaluations", j)),
             tcell(thesis_at(th["table_3_2"], filter, "minutes", j))});
  }
  // Theorem 5
  doc.paragraph("Theorem 5: with iota_bar = 0 the combined filter is the reformulated SVSF (3.100), so the CA search "
                "starts at J_RF exactly (checked); the improvement J_RF - J_CA is what the search found:");
  doc.table({"reading", "training", "J_RF", "J_CA at start", "start = RF", "J_CA", "J_RF - J_CA"});
  for (const char* reading : {"stated", "alt"}) {
    if (!sec.contains(reading)) continue;
    for (const auto& ca : sec[reading]["training"]) {
      if (ca["filter"] != "CA") continue;
      for (const auto& rf : sec[reading]["training"])
        if (rf["filter"] == "RF" && rf["training"] == ca["training"])
          doc.row({reading, ca["training"], fmt_num(rf["J"]), fmt_num(ca["start_J"]),
                   start_reproduces_rf(ca["start_J"].get<double>(), rf["J"].get<double>()) ? "yes" : "NO",
                   fmt_num(ca["J"]), fmt_num(rf["J"].get<double>() - ca["J"].get<double>())});
    }
  }
  // Table 3.3 and A.1
  auto param_table = [&](const std::string& filter, const std::vector<std::string>& keys, const json& thesis_table,
                         const std::string& title) {
    doc.paragraph(title);
    std::vector<std::string> header{"parameter", "reading"};
    for (int j = 0; j < 5; ++j) header.push_back(training_name(j));
    doc.table(header);
    for (const auto& key : keys) {
      for (const char* reading : {"stated", "alt"}) {
        if (!sec.contains(reading)) continue;
        std::vector<json> cells{key, reading};
        for (const auto& t : sec[reading]["training"])
          if (t["filter"] == filter) cells.push_back(fmt_num(t["parameters"][key]));
        cells.resize(header.size(), "-");
        doc.row(cells);
      }
      std::vector<json> cells{key, "thesis"};
      for (int j = 0; j < 5; ++j) {
        json v = nullptr;
        if (thesis_table.is_object() && thesis_table.contains(key)) v = thesis_table[key][static_cast<std::size_t>(j)];
        cells.push_back(tcell(v));
      }
      doc.row(cells);
    }
  };
  param_table("CA", {"alpha_bar", "beta_bar", "iota_bar", "eta", "zeta", "psi1", "psi2", "N"}, th["table_3_3"],
              "Table 3.3 analog (combined filter parameters):");
  std::string exceedings = "CA boundary-layer exceedings (Theta = 0) over the training run:";
  for (const auto& t : sec["stated"]["training"])
    if (t["filter"] == "CA")
      exceedings += fmt::format(" {}: {}/{};", t["training"].get<std::string>(), t["exceedings"].get<long>(), t["exceedings_possible"].get<long>());
  doc.paragraph(exceedings + " (thesis: 0/12000 for all five)");
  param_table("EKF", {"q11", "q12", "q22"}, th["table_a_1"]["EKF"], "Table A.1 analog (EKF):");
  param_table("SVSF", {"phi1", "phi2", "psi1", "psi2"}, th["table_a_1"]["SVSF"], "Table A.1 analog (SVSF):");

  // Table 3.4
  doc.paragraph("Table 3.4 analog (test, c_error (3.115) mean over the realizations; variance in report.json). "
                "\"thesis params\" runs the thesis's own Table A.1 / 3.3 parameters through the same test.");
  doc.table({"input", "training", "filter", "tuned, stated", "tuned, alternative", "thesis params, stated", "thesis params, alternative", "thesis"});
  auto find_mean = [&](const char* reading, double input, const json& training, const std::string& filter) -> json {
    if (!sec.contains(reading)) return nullptr;
    for (const auto& t : sec[reading]["test"])
      if (t["input"].get<double>() == input && t["filter"] == filter && t["training"] == training) return t["c_error_mean"];
    return nullptr;
  };
  for (const auto& input_json : th["table_3_4"].items()) {
    const double input = std::stod(input_json.key());
    const std::string in = fmt::format("{:+} K", input);
    for (int j = 0; j < 5; ++j)
      for (const char* filter : {"EKF", "SVSF", "CA"}) {
        const json tr = training_name(j), thesis_set = std::string("thesis ") + training_name(j);
        doc.row({in, training_name(j), filter, fmt_num(find_mean("stated", input, tr, filter)), fmt_num(find_mean("alt", input, tr, filter)),
                 fmt_num(find_mean("stated", input, thesis_set, filter)), fmt_num(find_mean("alt", input, thesis_set, filter)),
                 tcell(input_json.value()[filter][static_cast<std::size_t>(j)])});
      }
    doc.row({in, "-", "Meas", fmt_num(find_mean("stated", input, nullptr, "Meas")), fmt_num(find_mean("alt", input, nullptr, "Meas")),
             "", "", tcell(input_json.value()["Meas"])});
  }
  // Is the combined filter best in every case?
  for (const char* reading : {"stated", "alt"}) {
    if (!sec.contains(reading)) continue;
    for (bool thesis_params : {false, true}) {
      int cases = 0, ca_best = 0;
      for (const auto& input : sec[reading]["test"]) {
        if (input["filter"] != "CA") continue;
        const bool is_thesis = input["training"].is_string() && input["training"].get<std::string>().rfind("thesis", 0) == 0;
        if (is_thesis != thesis_params) continue;
        bool best = true;
        for (const auto& other : sec[reading]["test"])
          if (other["input"] == input["input"] && other["filter"] != "CA" &&
              (other["training"] == input["training"] || other["filter"] == "Meas"))
            best &= input["c_error_mean"].get<double>() < other["c_error_mean"].get<double>();
        ++cases;
        ca_best += best;
      }
      doc.paragraph(fmt::format("Combined filter best ({} reading, {} parameters): {} of {} cases.", reading,
                                thesis_params ? "the thesis's" : "tuned", ca_best, cases));
    }
  }
  doc.figures(sec["scenario"]);
}

}  // namespace smcv::analysis
