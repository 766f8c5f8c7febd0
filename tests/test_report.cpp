// The report is written from report.json and its HTML page is self-contained.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/report.hpp"

TEST(Report, HtmlIsSelfContainedAndJsonComparesWithThesis) {
  const std::string dir = std::string(::testing::TempDir()) + "smcv_report";
  std::filesystem::remove_all(dir);
  const int code = smcv::analysis::write_report(
      {std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml"}, dir, 2, false);
  EXPECT_EQ(code, 0);
  std::ifstream f(dir + "/index.html");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string html = ss.str();
  EXPECT_NE(html.find("<svg"), std::string::npos);
  // Links inside the page are fragments (href='#id' in gnuplot's SVG); anything else is external.
  EXPECT_FALSE(std::regex_search(html, std::regex("href=['\"][^#]")));
  for (const char* external : {"http://", "https://", "src=", "@import", "url("}) {
    // SVG namespaces are identifiers, not references; strip them before looking.
    std::string h = html;
    for (const char* ns : {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"})
      for (auto at = h.find(ns); at != std::string::npos; at = h.find(ns)) h.erase(at, std::string(ns).size());
    EXPECT_EQ(h.find(external), std::string::npos) << external;
  }
  std::ifstream j(dir + "/report.json");
  const auto rep = nlohmann::json::parse(j);
  bool tau2_named = false;
  for (const auto& r : rep["scenarios"][0]["comparison"])
    if (r["quantity"].get<std::string>().find("tau2") != std::string::npos && !r["difference"].is_null())
      tau2_named |= std::abs(r["difference"].get<double>()) > 0.5;
  EXPECT_TRUE(tau2_named);   // tau2 = 12.83 s computed vs 12.31 s printed
}
