#pragma once
// Scenarios of a plant written in the file itself (`kind: plant`): its states with their operating
// box, start box and dynamics x_i' = f_i + g_i u as expressions (plants/expression.hpp), its parameters
// with their box, its input and its limit, its output y_r = h; then the sections every plant scenario
// has (analysis/plant_study/plant_scenario.hpp).
#include <memory>
#include <string>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/plant_study/plant_study.hpp"

namespace smcv::analysis {

const schema::Section& plant_file_schema();

// Every check before work: the plant block (identifiers, distinct names, start and nominal inside their
// boxes, each expression parsed and its divisions, sqrt and log defined on the operating box x the
// parameter box), then load_plant_scenario's. Throws core::InvalidParameter naming the key, the
// expression and the column.
LoadedPlant load_plant_file(const std::string& path, bool allow_unsafe = false);

}  // namespace smcv::analysis
