#include "analysis/plant_study/plant_campaign.hpp"

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/studies/siso_csmc/campaign.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"

namespace smcv::analysis {

nlohmann::json run_plant_campaign(const PlantScenario& claimed, const std::string& name, const PlantRun& run,
                                  const std::string& unchecked_reason, const CampaignOptions& o) {
  check_campaign_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const PlantSetup x = draw_plant_run(claimed, o.seed, index);
    nlohmann::json line = siso_run_json(run(x));
    line["index"] = index;
    line["x0"] = x.x0, line["p"] = x.p;
    return line;
  });
  nlohmann::json summary = summarize_campaign(name, lines, o);
  if (!unchecked_reason.empty()) explain_unchecked(summary, unchecked_reason);
  return summary;
}

nlohmann::json run_plant_campaign(const PlantModel& m, const PlantScenario& claimed, const PlantScenario& simulated,
                                  const SisoChecks& c, const CampaignOptions& o) {
  return run_plant_campaign(claimed, simulated.loop.name, [&](const PlantSetup& x) { return simulate_plant(m, simulated, c, x); },
                            short_horizon(claimed.loop, c), o);
}

PlantSetup plant_setup_at(const PlantScenario& s, const std::vector<double>& u) {
  PlantSetup x;
  std::size_t k = 0;
  for (const auto& r : s.start) x.x0.push_back(r[0] + u.at(k++) * (r[1] - r[0]));
  for (const auto& r : s.parameter_box) x.p.push_back(r[0] + u.at(k++) * (r[1] - r[0]));
  return x;
}

PlantFalsification falsify_plant(const PlantScenario& s, const PlantRun& run, const SearchOptions& o) {
  PlantFalsification f;
  f.algorithm = o.algorithm;
  const int dims = static_cast<int>(s.start.size() + s.parameter_box.size());
  f.search = minimize_robustness(dims, [&](const std::vector<double>& u) {
    const SisoRun r = run(plant_setup_at(s, u));
    return robustness_of(r.verdicts, r.assumptions_hold);
  }, o);
  f.monte_carlo = sample_robustness([&](int k) {
    const SisoRun r = run(draw_plant_run(s, o.seed, k));
    return robustness_of(r.verdicts, r.assumptions_hold);
  }, o);
  return f;
}

std::string setup_text(const PlantModel& m, const PlantSetup& x) {
  std::string out;
  for (std::size_t i = 0; i < x.x0.size(); ++i)
    out += fmt::format("{}{} = {:.6g} {}", i ? ", " : "", m.states[i].name, x.x0[i], m.states[i].unit);
  for (std::size_t i = 0; i < x.p.size(); ++i)
    out += fmt::format("{}{} = {:.6g} {}", i ? ", " : "; ", m.parameters[i].name, x.p[i], m.parameters[i].unit);
  return out;
}

nlohmann::json plant_falsification_json(const PlantModel& m, const PlantScenario& s, const PlantFalsification& f) {
  nlohmann::json j = search_json(f.search);
  if (!f.search.at.empty()) {
    const PlantSetup at = plant_setup_at(s, f.search.at);
    j["parameters"] = {{"x0", at.x0}, {"p", at.p}, {"text", setup_text(m, at)}};
  }
  j["algorithm"] = f.algorithm;
  j["scenario"] = s.loop.name;
  j["monte_carlo"] = search_json(f.monte_carlo);
  j["monte_carlo_worst_robustness"] = j["monte_carlo"]["worst_robustness"];
  j["robustness"] = "min over the run's verdicts of margin / the smallest value of the bound it checks (< 0: exceeded)";
  j["parameterization"] = "the start state in the start box and the parameters in their box";
  return j;
}

}  // namespace smcv::analysis
