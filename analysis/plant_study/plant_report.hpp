#pragma once
// What a user's plant study prints and its report section: the certified bracket of (5.34), the
// theorem bounds, the campaign, the falsification and the widened-bound negative control, with a
// run's trace against the constraint and the tightness figure.
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/study.hpp"
#include "analysis/plant_study/plant_campaign.hpp"
#include "analysis/plant_study/plant_relay.hpp"

namespace smcv::analysis {

// The negative control: the controller enforces the bound l(er) (5.151) widened by this factor while the
// claims stay those of the scenario's l: its runs must exceed the claimed constraint.
inline constexpr double kPlantWidenedBound = 1.3;
PlantScenario widened_bound(const PlantScenario& s, double factor);

nlohmann::json plant_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const SisoChecks& c);
std::string plant_bounds_lines(const PlantModel& m, const PlantScenario& s, const SisoChecks& c);
// The relay's design (plant_relay.hpp): its brackets and a-priori bounds.
nlohmann::json relay_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const RelayDesign& d);
std::string relay_bounds_lines(const PlantModel& m, const PlantScenario& s, const RelayDesign& d);
// The relay's negative control: its switching gain's uncertainty (a_M, D) and mu scaled by this.
inline constexpr double kRelayWeakening = 0.05;

// A run's trace as CSV: step, t, y, ydot, u, sigma_r, l.
std::string plant_csv(const PlantModel& m, const PlantTrace& t);

nlohmann::json plant_section(const std::string& kind, const PlantModel& m, const PlantScenario& s, const ReportContext& ctx);
void plant_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
