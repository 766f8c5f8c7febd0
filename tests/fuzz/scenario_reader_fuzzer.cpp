// libFuzzer target over every scenario reader: the input is written to a scenario file and
// read the way the CLI reads it (the registry by `kind:`, then the study's reader, then the checks
// that run before any work). Every rejection must be core::InvalidParameter (exit 2); any other
// exception escapes and libFuzzer reports it, as it reports crashes, hangs and sanitizer findings.
//   cmake --preset fuzz && cmake --build build/fuzz --target scenario_reader_fuzzer
//   build/fuzz/tests/fuzz/scenario_reader_fuzzer -max_total_time=60 tests/fuzz/corpus
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "analysis/studies/cm_smc/cm_smc_scenario.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "analysis/studies/cstr_filters/cstr_scenario.hpp"
#include "analysis/studies/hrc_safety/safety_scenario.hpp"
#include "analysis/studies/incremona/incremona_scenario.hpp"
#include "analysis/studies/model_free/model_free_scenario.hpp"
#include "analysis/studies/registry.hpp"
#include "analysis/studies/sliding_methods/sliding_methods_scenario.hpp"
#include "analysis/studies/sliding_observers/sliding_observers_scenario.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {

const std::string& scratch_file() {
  static const std::string path = "/tmp/smcv_fuzz_" + std::to_string(getpid()) + ".yaml";
  return path;
}

void read_as_the_cli_does(const std::string& path) {
  const analysis::Study& study = analysis::study_of_file(path);
  if (study.kind == "constrained_smc") {
    const auto s = analysis::load_scenario(path);
    analysis::require_steps("fuzz", analysis::steps_per_run(s), analysis::kDefaultMaxSteps);
  } else if (study.kind == "hrc_safety") {
    const auto s = analysis::load_safety_scenario(path);
    analysis::require_steps("fuzz", analysis::safety_steps_per_run(s), analysis::kDefaultMaxSteps);
    analysis::with_stop_zone_size(s, 2 * s.safety.b);
  } else if (study.kind == "cm_smc") {
    const auto s = analysis::load_cm_smc_scenario(path);
    analysis::require_steps("fuzz", analysis::cm_smc_steps(s), analysis::kDefaultMaxSteps);
  } else if (study.kind == "sliding_methods") {
    analysis::load_sliding_methods_scenario(path);
  } else if (study.kind == "sliding_observers") {
    analysis::load_sliding_observers_scenario(path, analysis::kDefaultMaxSteps);
  } else if (study.kind == "incremona") {
    const auto s = analysis::load_incremona_scenario(path);
    analysis::require_steps("fuzz", analysis::incremona_steps_per_run(s) * s.runs, analysis::kDefaultMaxSteps);
  } else if (study.kind == "model_free") {
    const auto s = analysis::load_model_free_scenario(path);
    analysis::require_steps("fuzz", analysis::model_free_steps(s), analysis::kDefaultMaxSteps);
  } else {
    const auto s = analysis::load_cstr_study(path);
    if (s.alt_sigma_CA > 0) analysis::with_alt_reading(s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream f(scratch_file(), std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    read_as_the_cli_does(scratch_file());
  } catch (const core::InvalidParameter&) {   // a rejection, as it must be
  }
  return 0;
}
