// The campaign store and the outputs, tried as a hostile tester would: `verify` killed at every sync
// and every rename (strace's fault injection: the process gets SIGKILL at that system call) always
// leaves a directory that resumes to the uninterrupted campaign byte for byte; two processes on one
// directory; outputs that collide with inputs or with each other; symlinks planted in --out; edited
// campaign lines; claims no run checked; writes that fail (a full disk injected as ENOSPC, a full or
// closed standard output); strict --seed, --shard, --threads and paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace fs = std::filesystem;
using namespace smcv::testing;

namespace {

std::string read(const fs::path& path) { return read_file(path); }
void write(const fs::path& path, const std::string& text) { write_file(path, text); }

const std::string kSiso = std::string(SMCV_SOURCE_DIR) + "/scenarios/siso_constrained.yaml";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

fs::path temp_dir(const std::string& name) {
  // Per process: ctest runs the tests of this file as separate processes, several at once.
  const fs::path d = fs::path(::testing::TempDir()) / ("smcv_store_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The same command under strace: `inject` is strace's -e inject= expression (syscall:action:when=N).
// Only the main thread is traced (no -f): campaign lines are appended there with --threads 1 and the
// report's files are written there; gnuplot and the worker threads run untouched.
std::vector<std::string> under_strace(const std::string& inject, std::vector<std::string> args, bool follow = false) {
  std::vector<std::string> s{"strace", "-o", "/dev/null"};
  if (follow) s.push_back("-f");
  s.insert(s.end(), {"-e", "trace=" + inject.substr(0, inject.find(':')), "-e", "inject=" + inject, SMCV_BINARY});
  s.insert(s.end(), args.begin(), args.end());
  return s;
}

std::string kill_at(const std::string& call, int k) { return call + ":signal=KILL:when=" + std::to_string(k); }

std::vector<std::string> verify_args(const fs::path& dir, int runs, std::vector<std::string> more = {}) {
  std::vector<std::string> a{"verify", kSiso, "--runs", std::to_string(runs), "--threads", "1", "--quiet", "--out", dir.string()};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The reference: an uninterrupted campaign's runs.jsonl and summary.json.
struct Reference {
  std::string runs, summary;
};

const Reference& reference() {
  static const Reference ref = [] {
    const fs::path dir = temp_dir("reference");
    const Result r = run(cli(verify_args(dir, 6)));
    EXPECT_EQ(r.code, 0) << r.output;
    return Reference{read(dir / "runs.jsonl"), read(dir / "summary.json")};
  }();
  return ref;
}

// Every line but a torn last one is whole JSON and the count of whole lines is returned.
int whole_lines(const fs::path& file) {
  const std::string text = read(file);
  const auto lines = lines_of(text);
  int n = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& l = lines[k];
    if (k + 1 == lines.size() && !text.ends_with('\n')) break;
    EXPECT_EQ(l.front(), '{') << l;
    EXPECT_EQ(l.back(), '}') << l;
    ++n;
  }
  return n;
}

}  // namespace

TEST(CampaignStore, StraceInjectionIsAvailable) {
  // The fault tests below rely on it; a machine without strace must fail here, not pass them vacuously.
  const Result r = run({"strace", "-o", "/dev/null", SMCV_BINARY, "--version"});
  EXPECT_EQ(r.code, 0) << r.output;
  const Result k = run(under_strace("openat:signal=KILL:when=1", {"--version"}));
  EXPECT_EQ(k.signal, SIGKILL) << k.output;   // the injection reaches the suite's binary
}

// A SIGKILL before each write, sync and rename of `verify` (strace's injection at the k-th call of the
// main thread, k = 1, 2, ... until a run is no longer killed): the manifest, every appended batch of
// lines, their syncs, the final rewrite of runs.jsonl, summary.json, standard output. Whatever the
// instant, the lines left are lines of the uninterrupted campaign, and a resume completes it to the
// reference byte for byte.
TEST(CampaignStore, AKillAtEveryWriteSyncAndRenameLeavesAResumableCampaign) {
  const Reference& ref = reference();
  const auto ref_lines = lines_of(ref.runs);
  int kills = 0;
  for (const std::string call : {"write", "fdatasync", "fsync", "rename"}) {
    for (int k = 1; k <= 100; ++k) {
      SCOPED_TRACE(call + " #" + std::to_string(k));
      const fs::path dir = temp_dir("kill");
      const Result killed = run(under_strace(kill_at(call, k), verify_args(dir, 6)));
      if (killed.signal != SIGKILL) {   // past the last such call: it ran to its end
        EXPECT_EQ(killed.code, 0) << killed.output;
        EXPECT_GT(k, 1) << "no " << call << " call was injected";
        break;
      }
      ++kills;
      const int kept = fs::exists(dir / "runs.jsonl") ? whole_lines(dir / "runs.jsonl") : 0;
      for (const auto& l : lines_of(read(dir / "runs.jsonl"))) {   // nothing but the campaign's own lines
        if (l.ends_with('}')) {
          EXPECT_NE(std::find(ref_lines.begin(), ref_lines.end(), l), ref_lines.end()) << l;
        }
      }
      if (call == "rename" && k >= 2) {
        EXPECT_EQ(kept, static_cast<int>(ref_lines.size()));   // killed after the last run: none lost
      }
      const Result resumed = run(cli(verify_args(dir, 6, {"--resume"})));
      ASSERT_EQ(resumed.code, 0) << resumed.output;
      EXPECT_EQ(read(dir / "runs.jsonl"), ref.runs);
      EXPECT_EQ(read(dir / "summary.json"), ref.summary);
      for (const auto& e : fs::directory_iterator(dir))   // no temporary left behind
        EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
    }
  }
  EXPECT_GE(kills, 15);   // the manifest, six batches, the rewrite, the summary: written, synced, renamed
}

// A resume killed while it drops a torn last line (its atomic rewrite) keeps every whole line.
TEST(CampaignStore, AKillInsideTheResumesRewriteLosesNothing) {
  const Reference& ref = reference();
  const fs::path dir = temp_dir("torn");
  ASSERT_EQ(run(cli(verify_args(dir, 6))).code, 0);
  const auto lines = lines_of(ref.runs);
  write(dir / "runs.jsonl", lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n" + lines[3].substr(0, 40));
  const Result killed = run(under_strace(kill_at("rename", 1), verify_args(dir, 6, {"--resume"})));
  ASSERT_EQ(killed.signal, SIGKILL) << killed.output;
  EXPECT_EQ(whole_lines(dir / "runs.jsonl"), 3);
  const Result resumed = run(cli(verify_args(dir, 6, {"--resume"})));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(read(dir / "runs.jsonl"), ref.runs);
}

// Two processes on one directory: the second exits 2 naming the holder, whatever its flags, and the
// first's campaign ends whole. The first is held at its first sync for 3 s (strace's delay).
TEST(CampaignStore, ASecondProcessOnTheDirectoryIsRefused) {
  const Reference& ref = reference();
  const fs::path dir = temp_dir("lock");
  const fs::path log = dir.string() + "_first.txt";
  const pid_t pid = spawn(under_strace("fdatasync:delay_enter=3000000:when=1", verify_args(dir, 6)), log);
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 200 && !fs::exists(dir / "runs.jsonl"); ++i) usleep(10000);   // it holds the lock
  for (const char* flag : {"--force", "--resume"}) {
    const Result second = run(cli(verify_args(dir, 6, {flag})));
    EXPECT_EQ(second.code, 2) << flag << ": " << second.output;
    EXPECT_TRUE(has(second, "another process is writing this campaign (process ")) << second.output;
  }
  const Result first = wait_for(pid, log);
  EXPECT_EQ(first.code, 0) << first.output;
  EXPECT_EQ(read(dir / "runs.jsonl"), ref.runs);
  EXPECT_EQ(read(dir / "summary.json"), ref.summary);
  // Once it has ended, the lock is free again.
  EXPECT_EQ(run(cli(verify_args(dir, 6, {"--resume"}))).code, 0);
}

// No output replaces an input or another output; nothing is written through a symlink; an --out that
// holds someone else's files is refused unless --force.
TEST(CampaignStore, OutputsThatCollideAreRefused) {
  const fs::path dir = temp_dir("collide");
  const fs::path scenario = dir / "s.yaml";
  fs::copy_file(kSiso, scenario);
  const std::string original = read(scenario);
  const fs::path out = dir / "out";
  struct Case {
    std::vector<std::string> args;
    std::string word;
  };
  const std::vector<Case> cases{
      {{"bounds", scenario.string(), "--json", scenario.string()}, "is the input"},
      {{"bounds", scenario.string(), "--json", (dir / "." / "s.yaml").string()}, "is the input"},
      {verify_args(out, 2, {"--json", (out / "runs.jsonl").string()}), "the same file"},
      {verify_args(out, 2, {"--junit", (out / "manifest.json").string()}), "the same file"},
      {verify_args(out, 2, {"--json", (dir / "x.json").string(), "--junit", (dir / "x.json").string()}), "the same file"},
      {{"verify", scenario.string(), "--runs", "2", "--junit", scenario.string()}, "is the input"},
  };
  for (const auto& c : cases) {
    const Result r = run(cli(c.args));
    EXPECT_EQ(r.code, 2) << c.args[3] << ": " << r.output;
    EXPECT_TRUE(has(r, c.word)) << r.output;
  }
  EXPECT_EQ(read(scenario), original);
  EXPECT_FALSE(fs::exists(out / "runs.jsonl"));
  // Another tool's files in --out: refused, named; --force writes beside them and keeps them.
  const fs::path foreign = dir / "foreign";
  fs::create_directories(foreign);
  write(foreign / "manifest.json", "{\"tool\": \"other\"}\n");
  write(foreign / "notes.txt", "mine\n");
  Result r = run(cli(verify_args(foreign, 2)));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "a campaign is already there")) << r.output;
  fs::remove(foreign / "manifest.json");
  r = run(cli(verify_args(foreign, 2)));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "holds files that are not a campaign's (notes.txt)")) << r.output;
  EXPECT_EQ(run(cli(verify_args(foreign, 2, {"--force"}))).code, 0);
  EXPECT_EQ(read(foreign / "notes.txt"), "mine\n");
  // A symlink planted at a campaign file is never followed, not even with --force.
  const fs::path planted = dir / "planted";
  fs::create_directories(planted);
  write(dir / "victim.txt", "untouched\n");
  fs::create_symlink(dir / "victim.txt", planted / "summary.json");
  r = run(cli(verify_args(planted, 2, {"--force"})));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "is a symbolic link")) << r.output;
  fs::remove(planted / "summary.json");
  fs::create_symlink(dir / "victim.txt", planted / "runs.jsonl");
  r = run(cli(verify_args(planted, 2, {"--force"})));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(read(dir / "victim.txt"), "untouched\n");
  // --json through a symlink, and to a device, are refused too.
  fs::create_symlink(dir / "victim.txt", dir / "link.json");
  r = run(cli({"bounds", scenario.string(), "--json", (dir / "link.json").string()}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(read(dir / "victim.txt"), "untouched\n");
  r = run(cli({"bounds", scenario.string(), "--json", "/dev/null"}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "not a regular file")) << r.output;
}

// A campaign line is believed only when it is whole and consistent: each edit below exits 2 naming the
// file, the line and the key; none exits 3 or 0. A consistent line that exceeds a bound exits 1.
TEST(CampaignStore, EditedLinesAreRefusedNamingFileAndLine) {
  const Reference& ref = reference();
  const auto lines = lines_of(ref.runs);
  auto edit = [&](int line, const std::string& from, const std::string& to) {
    std::string l = lines[line];
    const auto at = l.find(from);
    EXPECT_NE(at, std::string::npos) << from << " in " << l;
    return l.replace(at, from.size(), to);
  };
  // The first verdict's margin and outcome as the line has them.
  const std::smatch m = [&] {
    std::smatch x;
    static const std::regex re("\"margin\":([-0-9.e+]+)");
    std::regex_search(lines[1], x, re);
    return x;
  }();
  ASSERT_FALSE(m.empty());
  const std::string margin = m[0];
  struct Case {
    std::string name, line, word;
  };
  const std::vector<Case> cases{
      {"margin -5, outcome holds", edit(1, margin, "\"margin\":-5"), "contradicts `margin` = -5"},
      {"passed false alone", edit(1, "\"passed\":true", "\"passed\":false"), "`passed` = false contradicts"},
      {"index wraps", edit(1, "\"index\":1", "\"index\":4294967297"), "`index` = 4294967297 must be an integer in [0, 6)"},
      {"index float", edit(1, "\"index\":1", "\"index\":1.0"), "`index` = 1.0 must be an integer"},
      {"margin missing", edit(1, margin + ",", ""), "`margin` is missing"},
      {"margin a string", edit(1, margin, "\"margin\":\"0.1\""), "`margin` = \"0.1\" must be a number"},
      {"unknown outcome", edit(1, "\"outcome\":\"holds\"", "\"outcome\":\"fine\""), "`outcome` = \"fine\" is not one of"},
      {"duplicate run", lines[0], "run 0 again (first on line 1)"},
      {"another campaign", edit(1, "\"campaign\":\"", "\"campaign\":\"0"), "a line of another campaign"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = temp_dir("edited");
    ASSERT_EQ(run(cli(verify_args(dir, 6))).code, 0);
    write(dir / "runs.jsonl", lines[0] + "\n" + c.line + "\n" + lines[2] + "\n");
    const Result r = run(cli(verify_args(dir, 6, {"--resume"})));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "runs.jsonl:2")) << r.output;
    EXPECT_TRUE(has(r, c.word)) << r.output;
  }
  // A consistent line whose bound was exceeded is believed: the campaign exits 1, the claim exceeded.
  std::string exceeded = edit(1, margin, "\"margin\":-5");
  exceeded = std::regex_replace(exceeded, std::regex("\"outcome\":\"[^\"]*\""), "\"outcome\":\"violated\"",
                                std::regex_constants::format_first_only);
  exceeded = std::regex_replace(exceeded, std::regex("\"passed\":true"), "\"passed\":false");
  const fs::path dir = temp_dir("exceeded");
  ASSERT_EQ(run(cli(verify_args(dir, 6))).code, 0);
  write(dir / "runs.jsonl", lines[0] + "\n" + exceeded + "\n" + lines[2] + "\n");
  const Result r = run(cli(verify_args(dir, 6, {"--resume"})));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "EXCEEDED")) << r.output;
}

// siso_constrained with 1000 steps: the horizon (1 s) ends before tf (6.85 s), so (5.95) and (5.118)
// apply in no run. They are listed as not checked in the text, summary.json and JUnit (<skipped>), and
// the command exits 2 unless --allow-unchecked.
TEST(CampaignStore, AClaimNoRunCheckedIsNeverAPass) {
  const fs::path dir = temp_dir("unchecked");
  std::string yaml = read(kSiso);
  const std::string from = "steps: 8000";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "steps: 1000");
  const fs::path scenario = dir / "short.yaml";
  write(scenario, yaml);
  const fs::path junit = dir / "j.xml", summary = dir / "s.json";
  Result r = run(cli({"verify", scenario.string(), "--runs", "4", "--quiet", "--junit", junit.string(), "--json", summary.string()}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "NOT CHECKED")) << r.output;
  EXPECT_TRUE(has(r, "sigma_r domain (5.95)")) << r.output;
  EXPECT_TRUE(has(r, "|er| <= er_M (5.118)")) << r.output;
  EXPECT_TRUE(has(r, "raise simulation.steps to >= ")) << r.output;
  EXPECT_TRUE(has(r, "--allow-unchecked")) << r.output;
  const Result b = run(cli({"bounds", scenario.string()}));
  EXPECT_EQ(b.code, 0) << b.output;
  EXPECT_TRUE(has(b, "warning: the claims that apply after tf will not be checked")) << b.output;
  const std::string xml = read(junit);
  EXPECT_NE(xml.find("skipped=\"2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"not checked: the horizon 1 s (simulation.steps 1000 x dt 0.001 s) ends before tf"),
            std::string::npos) << xml;
  const std::string json = read(summary);
  EXPECT_NE(json.find("\"claims_not_checked\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"passed\": false"), std::string::npos) << json;
  // The report of that scenario lists them as not checked too, in its overview and JUnit, and exits 2.
  const fs::path rep = dir / "rep", rep_xml = dir / "rep.xml";
  r = run(cli({"report", scenario.string(), "--runs", "4", "--quiet", "--out", rep.string(), "--junit", rep_xml.string()}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "siso_constrained: sigma_r domain (5.95): not checked")) << r.output;
  const std::string md = read(rep / "report.md");
  EXPECT_NE(md.find("| sigma_r domain (5.95) | - | - | - | 0 of 4 runs, campaign seed 15 | not checked ✗ (the horizon 1 s"), std::string::npos) << md;
  EXPECT_NE(read(rep_xml).find("skipped=\"2\""), std::string::npos) << read(rep_xml);
  r = run(cli({"verify", scenario.string(), "--runs", "4", "--quiet", "--allow-unchecked"}));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "NOT CHECKED")) << r.output;   // still listed
  // A robot move that ends at simulation.max_segment_s = 5 s, before its tf = 34.6 s: the claims after
  // tf are not checked, with that key and the value that reaches them.
  std::string robot = read(std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml");
  const std::string cut = "max_segment_s: 120";
  ASSERT_NE(robot.find(cut), std::string::npos);
  robot.replace(robot.find(cut), cut.size(), "max_segment_s: 5");
  write(dir / "cut.yaml", robot);
  r = run(cli({"verify", (dir / "cut.yaml").string(), "--runs", "2", "--quiet"}));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "|er| <= er_M after tf (5.118)")) << r.output;
  EXPECT_TRUE(has(r, "A->B: tf = 34.65 s (5.121) exceeds simulation.max_segment_s = 5 s")) << r.output;
  EXPECT_TRUE(has(r, "raise simulation.max_segment_s to >= 35")) << r.output;
  // The shipped horizon reaches every claim: 0, and no claim is listed as not checked.
  r = run(cli({"verify", kSiso, "--runs", "4", "--quiet"}));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(has(r, "NOT CHECKED")) << r.output;
}

// Every write is checked: standard output full or closed, and each of the report's writes failing with
// ENOSPC in turn (a full disk), exit 2 naming what could not be written.
TEST(CampaignStore, FailedWritesExit2) {
  for (const auto mode : {Stdout::kDevFull, Stdout::kClosed}) {
    const Result r = run(cli({"bounds", kSiso}), mode);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "standard output")) << r.output;
  }
  // The CSTR CM-SMC section (about 1 s): every write of its report in turn fails with ENOSPC, until a
  // run has no write left to fail (17 files and figures here).
  const fs::path dir = temp_dir("full");
  const std::string scenario = std::string(SMCV_SOURCE_DIR) + "/scenarios/cstr_cm_smc.yaml";
  const std::vector<std::string> report{"report", scenario, "--runs", "2", "--quiet", "--out", dir.string()};
  int failed = 0;
  for (int k = 1; k <= 100; ++k) {
    SCOPED_TRACE("write #" + std::to_string(k));
    fs::remove_all(dir);
    const Result r = run(under_strace("write:error=ENOSPC:when=" + std::to_string(k), report));
    if (r.code == 0) break;   // past the last write
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(has(r, "No space left on device")) << r.output;
    ++failed;
    for (const char* f : {"report.json", "report.md", "index.html"})   // never a part of a file
      EXPECT_FALSE(fs::exists(dir / f) && fs::file_size(dir / f) == 0) << f;
  }
  EXPECT_GE(failed, 10);
}

// Options parsed strictly, exit 2 naming the option.
TEST(CampaignStore, StrictOptions) {
  const fs::path dir = temp_dir("options");
  struct Case {
    std::vector<std::string> args;
    std::string word;
  };
  const std::vector<Case> cases{
      {{"verify", kSiso, "--runs", "2", "--seed", "-1"}, "--seed '-1'"},
      {{"verify", kSiso, "--runs", "2", "--seed", "18446744073709551616"}, "--seed"},
      {{"verify", kSiso, "--runs", "2", "--seed", "9007199254740993"}, "[0, 9007199254740992]"},
      {{"verify", kSiso, "--runs", "2", "--seed", "12abc"}, "--seed '12abc'"},
      {{"verify", kSiso, "--runs", "2", "--shard", "1/2junk"}, "--shard '1/2junk'"},
      {{"verify", kSiso, "--runs", "2", "--shard", " 1/2"}, "--shard"},
      {{"verify", kSiso, "--runs", "2", "--threads", "100000"}, "--threads"},
      {{"verify", kSiso, "--runs", "2", "--json", ""}, "--json: an empty value"},
      {{"bounds", kSiso, "--json", ""}, "--json: an empty value"},
  };
  for (const auto& c : cases) {
    const Result r = run(cli(c.args));
    EXPECT_EQ(r.code, 2) << c.args.back() << ": " << r.output;
    EXPECT_TRUE(has(r, c.word)) << c.args.back() << ": " << r.output;
  }
  EXPECT_EQ(run(cli({"verify", kSiso, "--runs", "2", "--quiet", "--seed", "9007199254740992", "--shard", "2/2"})).code, 0);
}

// Two report sections of the same name: each gets its own anchor and its own figure folder (the second
// "<name>-2"), so neither overwrites the other's figures and each contents link finds its own section.
TEST(CampaignStore, ReportSectionsOfTheSameNameStayApart) {
  const fs::path dir = temp_dir("twice");
  const std::string scenario = std::string(SMCV_SOURCE_DIR) + "/scenarios/cstr_cm_smc.yaml";
  const Result r = run(cli({"report", scenario, scenario, "--runs", "2", "--quiet", "--out", dir.string()}));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string html = read(dir / "index.html");
  EXPECT_NE(html.find("id='cstr_cm_smc'"), std::string::npos);
  EXPECT_NE(html.find("id='cstr_cm_smc-2'"), std::string::npos);
  EXPECT_NE(html.find("href='#cstr_cm_smc-2'"), std::string::npos);
  ASSERT_TRUE(fs::is_directory(dir / "figures" / "cstr_cm_smc-2"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "cstr_cm_smc-2" / "cstr_cm_smc_tracking.svg"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "cstr_cm_smc_tracking.svg"));
}
