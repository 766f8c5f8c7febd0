// crane_smcverify: smcverify with one more study, the gantry crane of gantry_crane.hpp (`kind:
// gantry_crane`). Every subcommand of smcverify works on its scenario files (crane_move.yaml).
#include "analysis/cli/count_allocations.hpp"   // bench's allocations per step (one translation unit)
#include "analysis/cli/run.hpp"
#include "analysis/plant_study/plant_study.hpp"
#include "analysis/studies/registry.hpp"
#include "gantry_crane.hpp"

int main(int argc, char** argv) {
  smcv::analysis::Registry registry = smcv::analysis::builtin_registry();
  registry.add(smcv::analysis::plant_study<GantryCrane>("gantry_crane", "a gantry crane's trolley under constrained SMC"));
  return smcv::cli::run(argc, argv, registry);
}
