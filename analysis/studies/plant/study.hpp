#pragma once
// The registry entry of `kind: plant`: a plant written in the scenario file (scenario.hpp), with the
// plant study's subcommands and report section (analysis/plant_study/plant_study.hpp).
#include "analysis/common/study.hpp"

namespace smcv::analysis {

Study plant_file_study();

}  // namespace smcv::analysis
