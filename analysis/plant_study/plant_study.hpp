#pragma once
// The study of a user's plant: a `Study` for the registry (analysis/common/registry.hpp) made from a
// plant written once in C++ (plants/input_affine_plant.hpp). It gives, for the plant's scenario files
// (`kind:` the user's): `bounds` (the certified bracket of (5.34) on the operating box and Theorems 8,
// 12, 14 / Corollary 15), `simulate`, `verify` (a seeded campaign over the start and parameter boxes),
// `falsify` (NLopt over the same boxes beside as many random runs) and a report section (bounds,
// bracket, campaign, falsification and the widened-bound negative control, with figures), with
// JUnit through `verify --junit` and `report --junit`. The guide: docs/own-plant.md.
#include <string>
#include <vector>

#include "analysis/common/study.hpp"
#include <functional>
#include <memory>

#include "analysis/plant_study/plant_model.hpp"
#include "analysis/plant_study/plant_scenario.hpp"

namespace smcv::analysis {

Study plant_study(PlantModel model, const std::string& kind, const std::string& title);

// The same study for plants read from the scenario file itself (analysis/studies/plant): `loader`
// reads a file into its plant and scenario (every check before work made), `schema` declares its keys.
struct LoadedPlant {
  std::shared_ptr<const PlantModel> model;
  PlantScenario scenario;
};
using PlantLoader = std::function<LoadedPlant(const std::string& path, bool allow_unsafe)>;
Study plant_study(const std::string& kind, const std::string& title, std::shared_ptr<const schema::Section> schema,
                  PlantLoader loader);

template <plants::InputAffinePlant P>
Study plant_study(const std::string& kind, const std::string& title) {
  return plant_study(plant_model<P>(), kind, title);
}

}  // namespace smcv::analysis
