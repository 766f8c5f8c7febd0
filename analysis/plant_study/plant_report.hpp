#pragma once
// What a user's plant study prints and its report section: the certified bracket of (5.34), the
// theorem bounds, the campaign, the falsification and the widened-bound negative control, with a
// run's trace against the constraint and the tightness figure.
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/study.hpp"
#include "analysis/plant_study/plant_campaign.hpp"

namespace smcv::analysis {

// The negative control: the controller enforces the bound l(er) (5.151) widened by this factor while the
// claims stay those of the scenario's l: its runs must exceed the claimed constraint.
inline constexpr double kPlantWidenedBound = 1.3;
PlantScenario widened_bound(const PlantScenario& s, double factor);

nlohmann::json plant_bounds_json(const std::string& kind, const PlantModel& m, const PlantScenario& s, const SisoChecks& c);
std::string plant_bounds_lines(const PlantModel& m, const PlantScenario& s, const SisoChecks& c);
// A run's trace as CSV: step, t, y, ydot, u, sigma_r, l.
std::string plant_csv(const PlantModel& m, const PlantTrace& t);

nlohmann::json plant_section(const std::string& kind, const PlantModel& m, const PlantScenario& s, const ReportContext& ctx);
void plant_document(const nlohmann::json& sec, Document& doc);

}  // namespace smcv::analysis
