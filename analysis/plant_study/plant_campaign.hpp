#pragma once
// The campaign and the falsification of a user's plant: runs drawn over the start box and the
// parameter box (draw_plant_run), each checked against the claimed scenario's bounds.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/common/robustness_search.hpp"
#include "analysis/plant_study/plant_simulation.hpp"

namespace smcv::analysis {

// One run from a setup: Algorithms 2-3 (simulate_plant) or the relay (simulate_relay), checked against
// the claimed scenario's bounds.
using PlantRun = std::function<SisoRun(const PlantSetup&)>;

// The campaign of `claimed`'s boxes, each run by `run`; `unchecked_reason`: why a claim may go
// unchecked ("" when the horizon reaches every claim).
nlohmann::json run_plant_campaign(const PlantScenario& claimed, const std::string& name, const PlantRun& run,
                                  const std::string& unchecked_reason, const CampaignOptions& o);
// Algorithms 2-3: `simulated` is the claimed scenario, or a variant of its controller (the negative control).
nlohmann::json run_plant_campaign(const PlantModel& m, const PlantScenario& claimed, const PlantScenario& simulated,
                                  const SisoChecks& checks, const CampaignOptions& o);

// The unit cube of the search: the start state in the start box, then the parameters in their box.
PlantSetup plant_setup_at(const PlantScenario& s, const std::vector<double>& u);

struct PlantFalsification {
  SearchResult search, monte_carlo;
  std::string algorithm;
};
PlantFalsification falsify_plant(const PlantScenario& s, const PlantRun& run, const SearchOptions& o);
nlohmann::json plant_falsification_json(const PlantModel& m, const PlantScenario& s, const PlantFalsification& f);

// "p = 0.1 m, v = 0 m/s, ...; M = 10 kg, ..." of a run's start and parameters.
std::string setup_text(const PlantModel& m, const PlantSetup& x);

}  // namespace smcv::analysis
