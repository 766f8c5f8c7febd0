// smcverify: the command line (analysis/cli/run.hpp) on the suite's own studies.
#include "analysis/cli/count_allocations.hpp"
#include "analysis/cli/run.hpp"
#include "analysis/studies/registry.hpp"

int main(int argc, char** argv) { return smcv::cli::run(argc, argv, smcv::analysis::builtin_registry()); }
