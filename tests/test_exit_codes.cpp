// One exit contract for every subcommand (docs/cli.md, exit codes): a table of subcommand x (good input,
// bad input, a violated hypothesis, the same with --allow-unsafe). --allow-unsafe lets a command run;
// it never turns a failed hypothesis into 0. Also: reach's budgets before work and its SIGINT stop.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_process.hpp"

namespace fs = std::filesystem;
using namespace smcv::testing;

namespace {

const std::string kDir = std::string(SMCV_SOURCE_DIR) + "/scenarios/";

fs::path variant(const std::string& file, const std::string& from, const std::string& to, const std::string& name) {
  std::string yaml = read_file(kDir + file);
  const auto at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) yaml.replace(at, from.size(), to);
  const fs::path path = fs::path(::testing::TempDir()) / (name + ".yaml");
  write_file(path, yaml);
  return path;
}

// The extra arguments that keep each subcommand short.
std::vector<std::string> args_of(const std::string& command, const std::string& scenario, std::vector<std::string> more) {
  std::vector<std::string> a{command, scenario, "--quiet"};
  if (command == "bounds" || command == "simulate") a.pop_back();
  if (command == "verify") a.insert(a.end(), {"--runs", "2"});
  if (command == "falsify") a.insert(a.end(), {"--budget", "2"});
  if (command == "reach") a.insert(a.end(), {"--steps", "20"});
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

TEST(ExitCodes, EverySubcommandOfTheSisoStudy) {
  const std::string good = kDir + "siso_constrained.yaml";
  const fs::path bad = variant("siso_constrained.yaml", "gamma: 0.8", "gamma: 1.2", "exit_bad");
  // The plant may do more than the law assumes (5.34): a violated hypothesis.
  const fs::path unsafe = variant("siso_constrained.yaml", "plant: {Psi_M: 1,", "plant: {Psi_M: 2,", "exit_unsafe");
  for (const std::string command : {"bounds", "simulate", "verify", "falsify", "reach"}) {
    SCOPED_TRACE(command);
    Result r = run(cli(args_of(command, good, {})));
    EXPECT_EQ(r.code, 0) << r.output;
    r = run(cli(args_of(command, bad.string(), {})));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "gamma")) << r.output;
    r = run(cli(args_of(command, unsafe.string(), {})));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "(5.34)")) << r.output;
    r = run(cli(args_of(command, unsafe.string(), {"--allow-unsafe"})));
    EXPECT_EQ(r.code, 2) << r.output;   // it ran, and it verifies nothing
    EXPECT_TRUE(has(r, "--allow-unsafe let it run with a hypothesis violated")) << r.output;
  }
}

TEST(ExitCodes, SafetyStopZoneBelowItsBound) {
  const std::string s = kDir + "prop21_safety.yaml";
  EXPECT_EQ(run(cli({"bounds", s})).code, 0);
  for (const std::string command : {"bounds", "falsify"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> a{command, s, "--b-m", "0.4"};
    if (command == "falsify") a.insert(a.end(), {"--budget", "1", "--quiet"});
    Result r = run(cli(a));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "(5.228)")) << r.output;
    a.push_back("--allow-unsafe");
    r = run(cli(a));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "--allow-unsafe let it run")) << r.output;
  }
}

// reach: the memory its pavings may need is bounded from the scenario before any work; an initial box
// that a fine grid would cut into more than max_boxes cells is refused before it is allocated.
TEST(ExitCodes, ReachBudgetsBeforeWork) {
  const std::string s = kDir + "siso_constrained.yaml";
  Result r = run(cli({"reach", s, "--quiet", "--steps", "10", "--max-memory", "1M"}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "reach.max_boxes = 200000")) << r.output;
  EXPECT_TRUE(has(r, "--max-memory")) << r.output;
  for (const char* bad : {"0", "-1", "1T", "12abc", ""}) {
    r = run(cli({"reach", s, "--quiet", "--max-memory", bad}));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
  }
  const fs::path fine = variant("siso_constrained.yaml", "cell_er: 1.0e-3", "cell_er: 1.0e-12", "exit_fine");
  const auto start = std::chrono::steady_clock::now();
  r = run(cli({"reach", fine.string(), "--quiet", "--steps", "10", "--json", "-"}));
  EXPECT_EQ(r.code, 1) << r.output;   // not proved: stopped at the budget
  EXPECT_TRUE(has(r, "\"failure\": \"max_boxes\"")) << r.output;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 60);
}

// SIGINT during reach: it stops at a step boundary, prints and writes what it proved, exit 4.
TEST(ExitCodes, ReachStopsOnSigintWithItsPartialResult) {
  const fs::path json = fs::path(::testing::TempDir()) / "smcv_reach_partial.json";
  fs::remove(json);
  const fs::path log = fs::path(::testing::TempDir()) / "smcv_reach_log.txt";
  const pid_t pid = spawn(cli({"reach", kDir + "siso_constrained.yaml", "--quiet", "--json", json.string()}), log);
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  const Result r = wait_for(pid, log);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_TRUE(has(r, "interrupted: the constraint is proved up to step")) << r.output;
  const std::string text = read_file(json);
  EXPECT_NE(text.find("\"failure\": \"interrupted\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"proved\": false"), std::string::npos) << text;
}

// A failed thread creation is caught before any work (exit 3 naming the cause), where libgomp would
// abort inside the parallel region: 1000 threads' stacks do not fit in a 1 GB address space, 2 do.
TEST(ExitCodes, ThreadsThatCannotStartAreNamed) {
  const std::string s = kDir + "siso_constrained.yaml";
  std::vector<std::string> limited{"prlimit", "--as=1000000000", SMCV_BINARY, "verify", s, "--runs", "2", "--quiet"};
  auto with = [&](const char* threads) {
    auto a = limited;
    a.insert(a.end(), {"--threads", threads});
    return run(a);
  };
  Result r = with("1000");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_TRUE(has(r, "cannot start 1000 worker threads")) << r.output;
  r = with("2");
  EXPECT_EQ(r.code, 0) << r.output;
  r = run(cli({"verify", s, "--runs", "2", "--quiet", "--threads", "1025"}));
  EXPECT_EQ(r.code, 2) << r.output;   // above the cap: bad input, not an attempt
}

// Absurd work is refused from the scenario alone: a predictive controller with nc = 999 would solve a
// dense QP in 1998 variables at each of 1500 steps.
TEST(ExitCodes, AbsurdPredictiveWorkIsRefused) {
  const fs::path big = variant("three_tank.yaml", "{type: PC, np: 70, nc: 69}", "{type: PC, np: 1000, nc: 999}", "exit_np");
  const auto start = std::chrono::steady_clock::now();
  const Result r = run(cli({"compare", big.string(), "--quiet"}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "controllers[")) << r.output;
  EXPECT_TRUE(has(r, "np = 1000, nc = 999")) << r.output;
  EXPECT_TRUE(has(r, "above the limit")) << r.output;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

// report --out: a folder of another tool's files is refused before any work, and left as it was; an
// earlier report's folder is written again, also one a failed report left with only its figures/.
TEST(ExitCodes, ReportRefusesAFolderThatIsNotAReport) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("exit_foreign_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file(dir / "notes.txt", "mine");
  Result r = run(cli({"report", kDir + "siso_constrained.yaml", "--runs", "2", "--quiet", "--out", dir.string()}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "holds notes.txt, which a report does not write: it is not a smcverify report folder")) << r.output;
  EXPECT_EQ(read_file((dir / "notes.txt").string()), "mine");
  EXPECT_FALSE(fs::exists(dir / "figures"));
  fs::remove(dir / "notes.txt");
  fs::create_directories(dir / "figures");
  r = run(cli({"report", kDir + "incremona.yaml", "--runs", "2", "--quiet", "--out", dir.string()}));
  EXPECT_EQ(r.code, 0) << r.output;
  r = run(cli({"report", kDir + "incremona.yaml", "--runs", "2", "--quiet", "--out", dir.string()}));
  EXPECT_EQ(r.code, 0) << r.output;   // its own earlier report
  fs::remove_all(dir);
}
