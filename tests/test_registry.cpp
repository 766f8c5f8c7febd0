// The registry is the one list of studies (analysis/studies/registry.hpp): every registered study
// validates its scenarios (the fuzzer calls Study::validate), ships an example scenario that it accepts
// and that names it, and has a seed of its own kind in the fuzz corpus.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "analysis/common/study.hpp"
#include "analysis/studies/registry.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;
using namespace smcv;

namespace {

const fs::path kSource(SMCV_SOURCE_DIR);

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The `kind:` of every corpus file that has one at the start of a line.
std::set<std::string> corpus_kinds() {
  std::set<std::string> kinds;
  const std::regex kind_line(R"((^|\n)kind:[ \t]*([A-Za-z_]+)[ \t]*(\r?\n|$))");
  for (const auto& f : fs::directory_iterator(kSource / "tests/fuzz/corpus")) {
    std::smatch m;
    const std::string text = read(f.path());
    if (std::regex_search(text, m, kind_line)) kinds.insert(m[2]);
  }
  return kinds;
}

}  // namespace

TEST(Registry, EveryStudyIsFuzzedFromItsOwnCorpusSeed) {
  const std::set<std::string> kinds = corpus_kinds();
  for (const auto& study : analysis::builtin_registry().all()) {
    EXPECT_TRUE(study.validate) << study.kind << " has no Study::validate: the fuzzer cannot read its scenarios";
    EXPECT_TRUE(kinds.count(study.kind)) << study.kind << ": no file of tests/fuzz/corpus has kind: " << study.kind;
  }
  EXPECT_FALSE(kinds.count("no_such_study"));   // the scan finds only kinds that are there
}

// Each study's example scenarios are accepted by its validate and name it; the same file with an
// unknown top-level key is rejected by it (exit 2), so validate reads the file rather than passing.
TEST(Registry, EveryStudyShipsAnExampleItValidates) {
  const fs::path tmp = fs::path(::testing::TempDir()) / ("smcv_registry_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  for (const auto& study : analysis::builtin_registry().all()) {
    ASSERT_FALSE(study.builtin_scenarios.empty()) << study.kind << " has no example scenario";
    for (const auto& name : study.builtin_scenarios) {
      const fs::path path = kSource / "scenarios" / name;
      ASSERT_TRUE(fs::is_regular_file(path)) << path;
      EXPECT_EQ(analysis::builtin_registry().of_file(path.string()).kind, study.kind) << path;
      EXPECT_NO_THROW(study.validate(path.string(), analysis::kDefaultMaxSteps)) << path;
      const fs::path bad = tmp / name;
      std::ofstream(bad) << read(path) << "\nno_such_key_in_any_study: 1\n";
      EXPECT_THROW(study.validate(bad.string(), analysis::kDefaultMaxSteps), core::InvalidParameter) << bad;
    }
  }
  fs::remove_all(tmp);
}
