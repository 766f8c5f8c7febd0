#include "analysis/studies/cm_smc/compare.hpp"

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "analysis/common/parallel_for.hpp"
#include "analysis/common/thesis_reference.hpp"

namespace smcv::analysis {

std::vector<CstrControllerRun> run_cstr_controllers(const CstrExperiment& x, const std::vector<CstrController>& list,
                                                    int threads) {
  std::vector<CstrControllerRun> runs(list.size());
  parallel_for(runs.size(), threads, [&](std::size_t i) { runs[i] = {list[i], run_cstr(x, list[i])}; });
  return runs;
}

nlohmann::json theorem6_json(const CstrRun& r) {
  int total = 0, checked = 0, held = 0, violated = 0, left = 0, uncertified = 0, by_step = 0, invariant = 0;
  double worst = -1, worst_gain = -1;
  nlohmann::json worst_ex = nullptr;
  for (const auto& e : r.excursions) {
    ++total;
    invariant += e.certified && e.invariant;
    if (!e.certified) ++uncertified;
    else if (e.ended_by_step) ++by_step;
    else if (!e.in_box) ++left;
    else {
      ++checked;
      const bool ok = e.duration >= 0 && e.duration <= e.bound && e.max_gain <= e.gain_bound;
      (ok ? held : violated) += 1;
      const double ratio = e.duration < 0 ? 1e300 : e.duration / e.bound;
      if (e.gain_bound > 0) worst_gain = std::max(worst_gain, e.max_gain / e.gain_bound);
      if (ratio > worst) {
        worst = ratio;
        worst_ex = {{"t1_min", e.t1}, {"duration", e.duration}, {"bound", e.bound}, {"sigma1", e.sigma1},
                    {"k1", e.k1}, {"max_gain", e.max_gain}, {"gain_bound", e.gain_bound}};
      }
    }
  }
  return {{"total", total},         {"checked", checked},       {"held", held},
          {"violated", violated},   {"left_box", left},         {"not_certified", uncertified},
          {"ended_by_step", by_step}, {"box_proven_invariant", invariant}, {"worst_duration_over_bound", worst < 0 ? nlohmann::json(nullptr) : nlohmann::json(worst)},
          {"worst_gain_over_bound", worst_gain < 0 ? nlohmann::json(nullptr) : nlohmann::json(worst_gain)},
          {"worst", worst_ex}};
}

std::vector<SectionClaim> theorem6_claims(const std::string& name, const nlohmann::json& e) {
  const int checked = e.at("checked").get<int>(), violated = e.at("violated").get<int>();
  const core::ClaimOutcome outcome = checked == 0  ? core::ClaimOutcome::kNotChecked
                                     : violated > 0 ? core::ClaimOutcome::kExceeded
                                                    : core::ClaimOutcome::kHolds;
  const std::string runs = fmt::format("{} of {} excursions checked", checked, e.at("total").get<int>());
  const std::string reason = checked == 0 ? "no excursion was checked (none certified, in its box and not ended by a reference step)" : "";
  auto ratio = [](const nlohmann::json& r) { return r.is_null() ? std::string("-") : fmt::format("{:.4g}", r.get<double>()); };
  std::vector<SectionClaim> out = {
      decided_claim(name + ": return time to the layer (Theorem 6)", "(4.71)-(4.75)", outcome,
                    fmt::format("{} excursions exceeded; worst duration / bound {}", violated, ratio(e.at("worst_duration_over_bound"))),
                    runs, reason),
      decided_claim(name + ": gain peak (Theorem 6)", "", outcome,
                    fmt::format("{} excursions exceeded; worst gain / bound {}", violated, ratio(e.at("worst_gain_over_bound"))), runs,
                    reason)};
  const char* ratios[] = {"worst_duration_over_bound", "worst_gain_over_bound"};
  for (int k = 0; k < 2; ++k)
    if (!e.at(ratios[k]).is_null()) out[k].claim.worst_ratio = e.at(ratios[k]).get<double>();
  return out;
}

nlohmann::json cm_smc_json(const CmSmcScenario& s, const std::string& path, const std::vector<CstrControllerRun>& runs) {
  const CstrExperiment& x = s.experiment;
  const nlohmann::json parameters = cm_smc_parameters(path);
  const nlohmann::json table = s.thesis.is_object() && s.thesis.contains("table_4_3") ? s.thesis["table_4_3"] : nlohmann::json();
  std::vector<ThesisRow> rows;
  nlohmann::json out{{"kind", "cm_smc"}, {"scenario", s.name}, {"file", path}, {"parameters", parameters},
                     {"units", {{"concentration", x.concentration_scale == 1 ? "mol/l" : "mol/m3"},
                                {"time", x.controller_time_unit_s == 60 ? "min" : "s"}}}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& cr : runs) {
    const std::string name = display_name(x, cr.controller);
    const CstrRun& r = cr.run;
    nlohmann::json c{{"name", name}, {"mean_e2", r.mean_e2}, {"mean_u2", r.mean_u2}, {"switchings", r.switchings_sampled},
                     {"switchings_fine", r.switchings_fine}, {"failed_solves", r.failed_solves},
                     {"identifier_healthy", r.identifier_healthy}, {"final_weight_change", r.final_weight_change}};
    rows.push_back(thesis_row(table.is_object() && table.contains(name) ? table[name] : nlohmann::json(),
                              cm_smc_row_parameters(parameters, cr.controller)));
    c["parameters_fnv1a"] = rows.back().hash;
    nlohmann::json t = rows.back().effective();
    if (t.is_object())
      for (const auto& [key, suite] : {std::pair{"int_e2", r.mean_e2}, std::pair{"int_u2", r.mean_u2}})
        if (t.contains(key) && t[key].is_number()) t[std::string(key) + "_difference_percent"] = 100 * (suite / t[key].get<double>() - 1);
    c["thesis"] = t;
    if (cr.controller == CstrController::kCmSmc) c["theorem6"] = theorem6_json(r);
    list.push_back(c);
  }
  out["thesis_reference"] = rows_summary(rows);
  out["controllers"] = list;
  const auto& sh = x.shape;
  out["identification"] = {{"weights", sh.weights()},
                           {"regressor", plants::describe(sh)},
                           {"run_of", display_name(x, runs.front().controller)},
                           {"final_weight_change", runs.front().run.final_weight_change}};
  const auto b = sliding_bounds(x);
  out["theorem6"] = {{"box_x1_mol_l", {x.box.x1_lo, x.box.x1_hi}}, {"box_x2_K", {x.box.x2_lo, x.box.x2_hi}},
                     {"cells", b.cells}, {"m_positive", b.m_positive}, {"full_rank", b.full_rank},
                     {"v_M", {{"value", b.v_M.value}, {"lo", b.v_M.lo}, {"hi", b.v_M.hi}}},
                     {"m_m", {{"value", b.m_m.value}, {"lo", b.m_m.lo}, {"hi", b.m_m.hi}}},
                     {"m_m_u_max", b.m_m.lo * x.cm.u_max},
                     {"bound_on_the_whole_box", b.m_m.lo * x.cm.u_max > b.v_M.hi}};
  return out;
}

int cm_smc_exit_code(const nlohmann::json& j) {
  int code = 0;
  if (!j["theorem6"]["m_positive"].get<bool>() || !j["theorem6"]["full_rank"].get<bool>()) {
    std::cerr << "smcverify: (4.87) or (4.93) is not certified on the operating box\n";
    code = 1;
  }
  for (const auto& c : j["controllers"]) {
    if (!c["identifier_healthy"].get<bool>()) {
      std::cerr << "smcverify: " << c["name"].get<std::string>() << ": the identifier lost positive definiteness\n";
      code = 1;
    }
    if (c.contains("theorem6") && c["theorem6"]["violated"].get<int>() > 0) {
      std::cerr << fmt::format("smcverify: {}: {} excursions exceeded Theorem 6's return-time or gain bound\n",
                               c["name"].get<std::string>(), c["theorem6"]["violated"].get<int>());
      code = 1;
    }
  }
  return code;
}

}  // namespace smcv::analysis
