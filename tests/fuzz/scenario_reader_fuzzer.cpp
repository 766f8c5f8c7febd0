// libFuzzer target over every scenario reader: the input is written to a scenario file and read the
// way the CLI reads it, the registry by `kind:`, then the study's Study::validate (its reader and
// the checks before any work), whichever study is registered. Every rejection must be
// core::InvalidParameter (exit 2); any other exception escapes and libFuzzer reports it, as it reports crashes, hangs and sanitizer findings.
//   cmake --preset fuzz && cmake --build build/fuzz --target scenario_reader_fuzzer
//   build/fuzz/tests/fuzz/scenario_reader_fuzzer -max_total_time=60 tests/fuzz/corpus
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "analysis/studies/registry.hpp"
#include "core/errors.hpp"

using namespace smcv;

namespace {

const std::string& scratch_file() {
  static const std::string path = "/tmp/smcv_fuzz_" + std::to_string(getpid()) + ".yaml";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream f(scratch_file(), std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const std::string& path = scratch_file();
    analysis::builtin_registry().of_file(path).validate(path, analysis::kDefaultMaxSteps);
  } catch (const core::InvalidParameter&) {   // a rejection, as it must be
  }
  return 0;
}
