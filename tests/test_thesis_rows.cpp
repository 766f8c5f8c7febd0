// Thesis comparison per row: a result row is compared with the thesis exactly when the parameters that
// row depends on are the thesis's. A copy of the three-tank scenario that keeps min-LS and changes the
// np = 10 controller's nc compares the first row and not the second; the text output shows the thesis
// value and the difference beside the suite's.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_process.hpp"

namespace fs = std::filesystem;
using namespace smcv::testing;

TEST(ThesisRows, EachRowIsComparedWhenItsOwnParametersAreTheThesis) {
  std::string yaml = read_file(std::string(SMCV_SOURCE_DIR) + "/scenarios/three_tank.yaml");
  const auto from = yaml.find("controllers:\n"), to = yaml.find("thesis:\n");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  yaml.replace(from, to - from, "controllers:\n  - {type: min-LS}\n  - {type: PC, np: 10, nc: 8}\n");
  const fs::path path = fs::path(::testing::TempDir()) / "thesis_rows.yaml";
  write_file(path, yaml);
  const fs::path json = fs::path(::testing::TempDir()) / "thesis_rows.json";
  const Result r = run(cli({"compare", path.string(), "--quiet", "--json", json.string()}));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(json));
  EXPECT_EQ(j["thesis_reference"]["status"], "1 of 2 rows with thesis values compared") << j["thesis_reference"].dump();
  const auto& min_ls = j["controllers"][0];
  ASSERT_TRUE(min_ls["thesis"].is_object()) << min_ls.dump();
  EXPECT_EQ(min_ls["thesis"]["mean_e2_m2"], 0.0032333);   // Table 4.2, as the scenario states it
  EXPECT_NEAR(min_ls["thesis"]["mean_e2_m2_difference_percent"].get<double>(),
              100 * (min_ls["mean_e2"].get<double>() / 0.0032333 - 1), 1e-9);
  EXPECT_EQ(j["controllers"][1]["thesis"], "different parameters") << j["controllers"][1].dump();
  // The text output: the thesis value and the difference on the compared row, the reason on the other.
  const Result text = run(cli({"compare", path.string(), "--quiet"}));
  ASSERT_EQ(text.code, 0) << text.output;
  EXPECT_TRUE(has(text, "(thesis: 1 of 2 rows with thesis values compared)")) << text.output;
  EXPECT_TRUE(has(text, "thesis: e^2 0.0032333 m^2 (suite ")) << text.output;
  EXPECT_TRUE(has(text, "thesis: different parameters")) << text.output;
}
