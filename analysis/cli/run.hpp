#pragma once
// The smcverify command line on a registry of studies: bounds | simulate | verify | tune | compare |
// falsify | reach | report | schema. Each scenario file's `kind:` names its study; the study says which
// subcommands it supports. The suite's smcverify runs it on builtin_registry(); a user's executable on
// a copy with its own studies added:
//
//   int main(int argc, char** argv) {
//     smcv::analysis::Registry registry = smcv::analysis::builtin_registry();
//     registry.add(smcv::analysis::plant_study<GantryCrane>("gantry_crane", "a gantry crane's trolley"));
//     return smcv::cli::run(argc, argv, registry);
//   }
//
// Exit codes: 0 every claim held and was checked, 1 a bound was exceeded, 2 bad input or a violated
// hypothesis, 3 internal error, 4 an interrupted reach.
#include "analysis/common/registry.hpp"

namespace smcv::cli {

int run(int argc, char** argv, const analysis::Registry& registry);

}  // namespace smcv::cli
