// JUnit XML (analysis/common/junit.hpp): the schema's required structure (testsuites > testsuite >
// testcase, the attributes CI systems read, counts that agree with the elements), escaping, and real
// `verify --junit` files: a passing campaign and one whose runs violate their assumptions.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "analysis/common/junit.hpp"

namespace {

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The suite's binary with `args` as its argument vector (no shell), its output discarded; the exit code.
int run(const std::vector<std::string>& args) {
  std::vector<std::string> all{SMCV_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::regex re(" " + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : std::string("<missing>");
}

struct Counts {
  int suites = 0, cases = 0, failures = 0;
};

// Checks the required structure and returns what it counted; a violation is a test failure.
Counts check_structure(const std::string& xml) {
  Counts c;
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  const auto root = xml.find("<testsuites ");
  EXPECT_NE(root, std::string::npos);
  const std::string root_tag = xml.substr(root, xml.find('>', root) - root);
  for (const char* a : {"tests", "failures", "errors"}) EXPECT_NE(attribute(root_tag, a), "<missing>") << a;
  EXPECT_NE(xml.find("</testsuites>"), std::string::npos);
  const std::regex suite_re("<testsuite ([^>]*)>([\\s\\S]*?)</testsuite>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), suite_re); it != std::sregex_iterator(); ++it) {
    ++c.suites;
    std::string tag(" ");
    tag += (*it)[1].str();
    const std::string body = (*it)[2].str();
    for (const char* a : {"name", "tests", "failures", "errors", "skipped", "time", "timestamp", "hostname"})
      EXPECT_NE(attribute(tag, a), "<missing>") << a;
    int cases = 0, failures = 0;
    const std::regex case_re("<testcase ([^>]*?)(/>|>([\\s\\S]*?)</testcase>)");
    for (auto ct = std::sregex_iterator(body.begin(), body.end(), case_re); ct != std::sregex_iterator(); ++ct) {
      ++cases;
      std::string ctag(" ");
      ctag += (*ct)[1].str();
      const std::string inner = (*ct)[3].str();
      EXPECT_NE(attribute(ctag, "name"), "<missing>");
      EXPECT_NE(attribute(ctag, "classname"), "<missing>");
      if (inner.find("<failure ") != std::string::npos) {
        ++failures;
        const std::string ftag = inner.substr(inner.find("<failure "));
        EXPECT_NE(attribute(ftag, "message"), "<missing>");
        EXPECT_NE(attribute(ftag, "type"), "<missing>");
      }
    }
    EXPECT_EQ(std::to_string(cases), attribute(tag, "tests"));
    EXPECT_EQ(std::to_string(failures), attribute(tag, "failures"));
    EXPECT_NE(body.find("<properties/>"), std::string::npos);
    EXPECT_NE(body.find("<system-out/>"), std::string::npos);
    c.cases += cases;
    c.failures += failures;
  }
  EXPECT_EQ(std::to_string(c.cases), attribute(root_tag, "tests"));
  EXPECT_EQ(std::to_string(c.failures), attribute(root_tag, "failures"));
  return c;
}

}  // namespace

TEST(Junit, StructureAndEscaping) {
  using smcv::analysis::JunitCase;
  const std::string xml = smcv::analysis::junit_xml(
      {{"a<b", {JunitCase{"|q'| <= l & \"c\"", "study.a", false, false, "ok"}, JunitCase{"x", "study.a", true, false, "run 3, seed 7, margin -0.5 < 0"}}},
       {"second", {JunitCase{"y", "study.b", false, true, "not applicable"}}}});
  const Counts c = check_structure(xml);
  EXPECT_EQ(c.suites, 2);
  EXPECT_EQ(c.cases, 3);
  EXPECT_EQ(c.failures, 1);
  EXPECT_NE(xml.find("name=\"|q&apos;| &lt;= l &amp; &quot;c&quot;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"run 3, seed 7, margin -0.5 &lt; 0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"not applicable\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("skipped=\"1\""), std::string::npos) << xml;
}

TEST(Junit, VerifyWritesOneCasePerPropertyAndFailuresCarryTheSeed) {
  const std::string dir = std::string(::testing::TempDir());
  const std::string ok = dir + "junit_ok.xml", bad = dir + "junit_bad.xml", checks = dir + "junit_checks.xml";
  const std::string scen = std::string(SMCV_SOURCE_DIR) + "/scenarios/";
  ASSERT_EQ(run({"verify", scen + "prop16_A_to_B.yaml", "--runs", "2", "--quiet", "--junit", ok}), 0);
  Counts c = check_structure(read(ok));
  EXPECT_EQ(c.suites, 1);
  EXPECT_GE(c.cases, 6);   // the monitored properties and the assumptions
  EXPECT_EQ(c.failures, 0);
  EXPECT_NE(read(ok).find("name=\"|er| &lt;= er_M after tf (5.118)\""), std::string::npos);
  // A stop zone below (5.228): the runs' assumptions fail, the case says so with the seed.
  ASSERT_EQ(run({"verify", scen + "prop21_safety.yaml", "--runs", "2", "--b-m", "0.4", "--allow-unsafe", "--quiet", "--junit", bad}), 2);
  const std::string x = read(bad);
  c = check_structure(x);
  EXPECT_GE(c.failures, 1);
  EXPECT_NE(x.find("2 of 2 runs had their assumptions violated (they verify nothing); 2 runs, campaign seed"), std::string::npos) << x;
  ASSERT_EQ(run({"verify", scen + "sliding_observers.yaml", "--runs", "2", "--junit", checks}), 0);
  c = check_structure(read(checks));
  EXPECT_EQ(c.cases, 10);   // the observers' eight, the differentiator as a companion-form and an input-affine observer
  EXPECT_EQ(c.failures, 0);
  // report --junit: one suite per section, named kind.scenario.
  const std::string rep = dir + "junit_report.xml";
  ASSERT_EQ(run({"report", scen + "sliding_observers.yaml", scen + "incremona.yaml", "--runs", "2", "--quiet", "--out",
                 dir + "junit_report", "--junit", rep}),
            0);
  const std::string r = read(rep);
  c = check_structure(r);
  EXPECT_EQ(c.suites, 2);
  EXPECT_NE(r.find("name=\"sliding_observers.sliding_observers\""), std::string::npos) << r;
  EXPECT_EQ(c.cases, 10 + 3 + 2);   // the observers' ten; incremona's domain of attraction: its three claims; the relative-degree-one case's two
  EXPECT_NE(r.find("name=\"from S_I the trajectory keeps S_b (5.3)\""), std::string::npos) << r;
  // The claims a section states outside campaigns are cases too, as in the report's overview: the CSTR
  // section's Theorem 6 (return time and gain peak of CM-SMC), which held.
  const std::string cm = dir + "junit_cm.xml";
  ASSERT_EQ(run({"report", scen + "cstr_cm_smc.yaml", "--quiet", "--out", dir + "junit_cm", "--junit", cm}), 0);
  const std::string t = read(cm);
  c = check_structure(t);
  EXPECT_EQ(c.cases, 2);
  EXPECT_EQ(c.failures, 0);
  EXPECT_NE(t.find("name=\"CM-SMC: return time to the layer (Theorem 6) (4.71)-(4.75)\""), std::string::npos) << t;
}
