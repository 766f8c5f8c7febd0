// Bad input exits 2 with a message naming the field, the value, the rule and the equation.
#include <gtest/gtest.h>

#include <array>
#include <iterator>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace {

std::string base_scenario(const std::string& file = "prop16_A_to_B.yaml") {
  std::ifstream f(std::string(SMCV_SOURCE_DIR) + "/scenarios/" + file);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct Result {
  int code;
  std::string output;
};

// The program's output (stderr included) and exit code for a command line of the suite's binary.
Result run_command(const std::string& args) {
  FILE* pipe = popen((std::string(SMCV_BINARY) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

Result run_cli(const std::string& command, const std::string& yaml, const std::string& name,
               const std::string& args = "") {
  const std::string path = std::string(::testing::TempDir()) + name + ".yaml";
  std::ofstream(path) << yaml;
  return run_command(command + " " + path + " " + args);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

Result run_bounds(const std::string& yaml, const std::string& name, const std::string& args = "") {
  return run_cli("bounds", yaml, name, args);
}

void expect_rejected(const std::string& yaml, const std::string& name,
                     const std::vector<std::string>& words, const std::string& command = "bounds") {
  const Result r = run_cli(command, yaml, name, command == "tune" ? "--budget 1 --quiet" : "");
  EXPECT_EQ(r.code, 2) << name << ": " << r.output;
  for (const auto& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << name << " lacks '" << w << "': " << r.output;
}

}  // namespace

TEST(CliBadInput, BaseScenarioIsAccepted) { EXPECT_EQ(run_bounds(base_scenario(), "ok").code, 0); }

TEST(CliBadInput, GammaOutsideUnitInterval) {
  expect_rejected(replace(base_scenario(), "gamma: 0.8", "gamma: 1.2"), "gamma", {"controller", "gamma = 1.2", "(0, 1)", "(5.39)"});
}
TEST(CliBadInput, MuCBelowMuR) {
  expect_rejected(replace(base_scenario(), "mu_c: 75", "mu_c: 50"), "muc", {"mu_c1 = 50", "mu_r = 75", "Theorem 12"});
  // Per constraint (Section 5.1.2): [c1, c2], each checked; a list of another length is refused.
  expect_rejected(replace(base_scenario(), "mu_c: 75", "mu_c: [80, 50]"), "muc2", {"mu_c2 = 50", "mu_r = 75", "Theorem 12"});
  expect_rejected(replace(base_scenario(), "mu_c: 75", "mu_c: [80]"), "muc3", {"controller.mu_c", "a number (for both) or a list [mu_c1, mu_c2]"});
  EXPECT_EQ(run_bounds(replace(base_scenario(), "mu_c: 75", "mu_c: [75, 90]"), "muc_ok").code, 0);
}
TEST(CliBadInput, NonPositiveWidth) {
  expect_rejected(replace(base_scenario(), "eps_r: 0.007", "eps_r: -0.007"), "eps", {"eps_r = -0.007", "> 0", "(5.56)"});
  expect_rejected(replace(base_scenario(), "eps_c: 0.007", "eps_c: 0"), "epsc", {"controller.eps_c = 0 y/s", "must be > 0", "(5.57)"});
  expect_rejected(replace(base_scenario(), "eps_c: 0.007", "eps_c: [0.007, -1]"), "epsc2", {"controller.eps_c[1] = -1 y/s", "must be > 0", "(5.57)"});
}
TEST(CliBadInput, EtaMNotBelowMinEta) {
  expect_rejected(replace(base_scenario(), "eta_m: 0.166", "eta_m: 0.17"), "etam", {"eta_m = 0.17", "b_c - eps_c", "(5.37)"});
}
TEST(CliBadInput, EtaDotMBelowComputedSup) {
  expect_rejected(replace(base_scenario(), "eta_dot_M: 1.94", "eta_dot_M: 1.9"), "etadot", {"eta_dot_M = 1.9", "1.936", "(5.38)"});
}
TEST(CliBadInput, NotFiniteValue) {
  expect_rejected(replace(base_scenario(), "beta: 5", "beta: .nan"), "nan", {"controller.beta", "finite"});
  expect_rejected(replace(base_scenario(), "beta: 5", "beta: .inf"), "inf", {"controller.beta", "finite"});
}
TEST(CliBadInput, UnknownAndMissingKeys) {
  expect_rejected(replace(base_scenario(), "mu_r: 75", "mu_rr: 75"), "unknown", {"controller.mu_rr", "unknown key"});
  expect_rejected(replace(base_scenario(), "  mu_alpha: 35\n", ""), "missing", {"controller.mu_alpha", "missing key"});
}
TEST(CliBadInput, WaypointOutOfReach) {
  expect_rejected(replace(base_scenario(), "x_m: -0.700", "x_m: -1.700"), "reach", {"waypoints[1]", "out of the arm's reach", "(5.149)"});
}
TEST(CliBadInput, PsiMBelowCertifiedLowerBound) {
  expect_rejected(replace(base_scenario(), "Psi_M: 10", "Psi_M: 5"), "psi", {"Psi_M = 5", "6.85", "(5.156)"});
}
// Under computed torque on the nominal model Gamma_j = 1 (5.157): a bracket [Gamma_m, Gamma_M] without 1
// certifies nothing.
TEST(CliBadInput, GammaBracketWithoutOneIsRefused) {
  expect_rejected(replace(base_scenario(), "Gamma_m: 1\n  Gamma_M: 1\n", "Gamma_m: 1.2\n  Gamma_M: 1.5\n"), "gamma_bracket",
                  {"Gamma_m <= Gamma_j = 1 <= Gamma_M", "Gamma_m = 1.2", "(5.157)"});
}
TEST(CliBadInput, PsiMInsideBracketRunsButIsNotCertified) {
  const Result r = run_bounds(replace(base_scenario(), "Psi_M: 10", "Psi_M: 6.853"), "bracket");
  EXPECT_EQ(r.code, 0) << r.output;
  // Per joint: joint 1's sup |Psi_1| <= 6.856 is not certified below 6.853, joint 2's
  // sup |Psi_2| <= 3.69 is.
  EXPECT_NE(r.output.find("sup |Psi_1| in [6.85"), std::string::npos) << r.output;
  const auto first = r.output.find("NOT certified");
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("NOT certified", first + 1), std::string::npos) << "joint 2 is certified: " << r.output;
  EXPECT_LT(first, r.output.find("sup |Psi_2|")) << r.output;
}

// Safety scenarios.
TEST(CliBadInput, SafetyScenarioIsAcceptedAndReportsTheSafetyKeys) {
  const Result r = run_bounds(base_scenario("prop21_safety.yaml"), "safety_ok", "--json -");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* key : {"\"safety\"", "\"qdot_M_rad_s\"", "\"v_collision_bound_m_s\"", "\"tau_s\"",
                          "\"b_required_m\"", "\"b_m\"", "\"er_M_rad\"", "\"thesis\""})
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
}
TEST(CliBadInput, StopZoneBelowTheorem20Condition) {
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "b_m: 1.75", "b_m: 1.7"), "b_small",
                  {"safety.b_m = 1.7", "1.7374", "(5.228)"});
  // Behind --allow-unsafe it runs, says why the theorem does not apply, and still exits 2: its
  // results verify nothing.
  const Result r = run_bounds(replace(base_scenario("prop21_safety.yaml"), "b_m: 1.75", "b_m: 1.7"), "b_unsafe",
                              "--allow-unsafe");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("does not apply"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verify nothing (exit 2)"), std::string::npos) << r.output;
}
TEST(CliBadInput, ObstacleFasterThanItsBound) {
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "y_m: 2.0, speed_m_s: 1.0", "y_m: 2.0, speed_m_s: 1.5"),
                  "leg_speed", {"safety.obstacle.path[0].speed_m_s = 1.5", "v_max_m_s = 1", "(5.196)"});
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "v_max_m_s: 1.0", "v_max_m_s: 1.1"), "v_max",
                  {"m v_oc,M", "eta_dot_M = 0.16", "(5.220)"});
}
TEST(CliBadInput, ObstacleStartingInsideTheStopZone) {
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "start_m: [-0.5, 5.0]", "start_m: [0.5, 1.0]"),
                  "start", {"safety.obstacle.start_m", "outside the stop zone", "Algorithm 4"});
}
TEST(CliBadInput, EtaMAboveContourGraphFloor) {
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "eta_m: 0.17", "eta_m: 0.174"), "etam_safety",
                  {"eta_m = 0.174", "l_low - eps_c", "(5.221)"});
}
TEST(CliBadInput, SafetyAndQuadraticBoundTogether) {
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "controller:", "constraints: {a_c: 0.6, b_c_deg_s: 10, c_c_deg_s: 70}\ncontroller:"),
                  "both", {"constraints", "contour_graph", "(5.198)"});
}

// Filter studies: parameter sets outside their domains, checked before any training.
TEST(CliBadInput, FilterParametersOutsideTheirDomains) {
  const std::string base = base_scenario("cstr_filters.yaml");
  expect_rejected(replace(base, "filter: SVSF, phi1: 0.9999891", "filter: SVSF, phi1: 1.0"), "phi",
                  {"evaluate[1].phi1 = 1", "in [0, 1)", "(3.9)"}, "tune");
  expect_rejected(replace(base, "psi1: 4.0112549", "psi1: -4"), "svsf_psi", {"evaluate[1].psi1 = -4", "> 0", "(3.17)"}, "tune");
  expect_rejected(replace(base, "alpha_bar: 0.19405, beta_bar: 0.000121", "alpha_bar: 0.9, beta_bar: 0.2"), "ab",
                  {"evaluate[2]", "alpha_bar + beta_bar = 1.1", "(3.64)"}, "tune");
  expect_rejected(replace(base, "N: 293", "N: 0"), "n", {"evaluate[2].N = 0", "integer in [1, 2147483647]", "(3.53)"}, "tune");
  expect_rejected(replace(base, "N: 293", "N: 2.5"), "n_int", {"evaluate[2].N", "integer", "(3.53)"}, "tune");
  expect_rejected(replace(base, "q12: -0.0001,", "q12: 5,"), "q", {"evaluate[0]", "ekf.Q", "semidefinite", "(3.111)"}, "tune");
  expect_rejected(replace(base, "sigma_T_K: 0.5", "sigma_T_K: 0"), "r", {"noise.sigma_T_K", "(3.104)", "positive definite"}, "tune");
}
// The study interface: `kind:` picks the study, which says what it supports.
TEST(CliBadInput, SubcommandTheStudyDoesNotSupport) {
  const Result r = run_bounds(base_scenario("cstr_filters.yaml"), "study_bounds");
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* w : {"cstr_filters", "does not support `smcverify bounds`", "supports: tune, report"})
    EXPECT_NE(r.output.find(w), std::string::npos) << w << ": " << r.output;
  const Result t = run_cli("tune", base_scenario(), "robot_tune", "--budget 1 --quiet");
  EXPECT_EQ(t.code, 2) << t.output;
  EXPECT_NE(t.output.find("supports: bounds, simulate, verify, falsify, design, bench, report"), std::string::npos) << t.output;
}

// falsify: a budget outside [1, 100000], an unknown algorithm, a study without it: exit 2.
TEST(CliBadInput, FalsifyBudgetAlgorithmAndStudy) {
  const Result b = run_cli("falsify", base_scenario(), "falsify_budget", "--budget 0 --quiet");
  EXPECT_EQ(b.code, 2) << b.output;
  for (const char* w : {"--budget", "must be in [1, 100000]", "simulations of the search"})
    EXPECT_NE(b.output.find(w), std::string::npos) << w << ": " << b.output;
  const Result a = run_cli("falsify", base_scenario(), "falsify_algorithm", "--budget 1 --algorithm simplex --quiet");
  EXPECT_EQ(a.code, 2) << a.output;
  for (const char* w : {"--algorithm 'simplex'", "isres, crs2, direct_l, esch"})
    EXPECT_NE(a.output.find(w), std::string::npos) << w << ": " << a.output;
  const Result s = run_cli("falsify", base_scenario("cstr_filters.yaml"), "falsify_study", "--budget 1 --quiet");
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_NE(s.output.find("does not support `smcverify falsify`"), std::string::npos) << s.output;
}
// siso_csmc and reach: a plant beyond the law's (5.34) names the bound; reach --steps < 1, an
// initial box outside the constraint, and a study without reach: exit 2.
TEST(CliBadInput, SisoPlantStepsBoxAndStudy) {
  const std::string siso = base_scenario("siso_constrained.yaml");
  expect_rejected(replace(siso, "plant: {Psi_M: 1,", "plant: {Psi_M: 1.5,"), "siso_plant",
                  {"plant.Psi_M = 1.5 exceeds the bound the law assumes, controller.Psi_M = 1", "(5.34)", "--allow-unsafe"});
  expect_rejected(replace(siso, "initial: {er: [0.45, 0.5], ydot: [0, 0.05]}", "initial: {er: [0.45, 0.5], ydot: [0, 0.7]}"),
                  "siso_box", {"max |y'(t0)| = 0.7", "(5.115), (5.144)"}, "verify --runs 1");
  const Result st = run_cli("reach", siso, "reach_steps", "--steps 0 --quiet");
  EXPECT_EQ(st.code, 2) << st.output;
  for (const char* w : {"--steps", "must be in [1, 10000000]", "reach horizon"})
    EXPECT_NE(st.output.find(w), std::string::npos) << w << ": " << st.output;
  const Result k = run_cli("reach", base_scenario(), "reach_robot", "--quiet");
  EXPECT_EQ(k.code, 2) << k.output;
  EXPECT_NE(k.output.find("does not support `smcverify reach`"), std::string::npos) << k.output;
  const Result f = run_cli("falsify", siso, "siso_budget", "--budget 0 --quiet");
  EXPECT_EQ(f.code, 2) << f.output;
  EXPECT_NE(f.output.find("--budget"), std::string::npos) << f.output;
  const Result ok = run_cli("reach", siso, "reach_short", "--steps 20 --quiet --json -");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("\"proved\": true"), std::string::npos) << ok.output;
}

TEST(CliBadInput, MissingOrUnknownKind) {
  expect_rejected(replace(base_scenario(), "kind: constrained_smc\n", ""), "no_kind",
                  {"kind: missing key", "allowed: constrained_smc, hrc_safety, cstr_filters"});
  expect_rejected(replace(base_scenario(), "kind: constrained_smc", "kind: mpc"), "bad_kind",
                  {"kind: 'mpc' is not a study", "allowed: constrained_smc, hrc_safety, cstr_filters"});
  expect_rejected(replace(base_scenario(), "format_version: 1", "format_version: 2"), "version",
                  {"format_version: '2' is not supported", "must be 1"});
  expect_rejected(replace(base_scenario(), "format_version: 1\n", ""), "no_version", {"format_version: missing key"});
}
TEST(CliBadInput, KindAndBlocksDisagree) {
  // A robot scenario that declares itself a safety study lacks the safety block, and vice versa.
  expect_rejected(replace(base_scenario(), "kind: constrained_smc", "kind: hrc_safety"), "robot_as_safety",
                  {"constraints", "contour_graph", "(5.198)"});
  expect_rejected(replace(base_scenario("prop21_safety.yaml"), "kind: hrc_safety", "kind: constrained_smc"),
                  "safety_as_robot", {"safety: unknown key"});
}
TEST(CliBadInput, SafetyOptionsOnARobotScenario) {
  const Result r = run_bounds(base_scenario(), "b_m_robot", "--b-m 1.0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--b-m: scenario prop16_A_to_B has no safety block"), std::string::npos) << r.output;
}

// Hardening: scenario text never reaches a shell or leaves the output folder.
TEST(CliBadInput, NamesThatWouldReachAShellOrLeaveTheOutputFolder) {
  const std::string marker = std::string(::testing::TempDir()) + "smcv_pwned";
  std::remove(marker.c_str());
  const std::string out = std::string(::testing::TempDir()) + "smcv_report_names";
  const Result quote = run_cli("report", replace(base_scenario(), "name: prop16_A_to_B",
                                                 "name: \"x'; touch " + marker + "; echo '\""),
                               "name_quote", "--runs 1 --quiet --out " + out);
  EXPECT_EQ(quote.code, 2) << quote.output;
  EXPECT_NE(quote.output.find("name: 'x'; touch"), std::string::npos) << quote.output;
  EXPECT_NE(quote.output.find("must be 1-64 characters"), std::string::npos) << quote.output;
  EXPECT_FALSE(std::ifstream(marker).good()) << "the scenario name ran a command";
  expect_rejected(replace(base_scenario(), "name: prop16_A_to_B", "name: ../../escape"), "name_dots",
                  {"name: '../../escape'", "must be 1-64 characters"});
  expect_rejected(replace(base_scenario(), "{name: B,", "{name: \"B' t 'x\","), "waypoint_quote",
                  {"waypoints[1].name", "must be 1-64 characters"});
}

// Bad input of every kind exits 2 naming the field.
TEST(CliBadInput, DuplicateKeysAndWrongTypes) {
  expect_rejected(replace(base_scenario(), "mu_r: 75", "mu_r: 75\n  mu_r: 80"), "duplicate",
                  {"controller.mu_r", "duplicate key"});
  expect_rejected(replace(base_scenario(), "name: prop16_A_to_B", "name: [a, b]"), "name_list",
                  {"name: must be a text"});
  expect_rejected(replace(base_scenario(), "integrator: euler", "integrator: {a: 1}"), "integrator_map",
                  {"simulation.integrator: must be a text"});
  expect_rejected(replace(base_scenario(), "run_to_tf: true", "run_to_tf: yes please"), "bool",
                  {"simulation.run_to_tf", "must be true or false"});
  // Text that is not UTF-8 (raw bytes in the free-form thesis block, in the name) is refused where it
  // is read: no JSON output could carry it (found by the fuzzer; YAML's \x escapes are code points, valid).
  expect_rejected(replace(base_scenario(), "thesis:", "thesis:\n  note: a\xff\xfe" "b"), "utf8_thesis",
                  {"thesis.note: must be UTF-8 text"});
  expect_rejected(replace(base_scenario(), "name: prop16_A_to_B", "name: prop16\xff"), "utf8_raw", {"must be UTF-8 text"});
}
TEST(CliBadInput, IntegersOutOfRangeOrFractional) {
  expect_rejected(replace(base_scenario(), "seed: 16", "seed: 16.5"), "seed_fraction",
                  {"campaign.seed", "'16.5' is not an integer"});
  expect_rejected(replace(base_scenario(), "seed: 16", "seed: -1"), "seed_negative",
                  {"campaign.seed = -1", "must be an integer in [0, 9007199254740992]"});
  expect_rejected(replace(base_scenario(), "seed: 16", "seed: 1e30"), "seed_huge", {"campaign.seed", "not an integer"});
  const std::string cstr = base_scenario("cstr_filters.yaml");
  expect_rejected(replace(cstr, "models: 5", "models: 4000000000"), "models", {"training.models", "[1, 10]"}, "tune");
  expect_rejected(replace(cstr, "realizations: 100", "realizations: 1.5"), "realizations",
                  {"test.realizations", "not an integer"}, "tune");
}
TEST(CliBadInput, CommandLineErrorsExitTwo) {
  const Result unknown = run_bounds(base_scenario(), "cli_unknown", "--no-such-option");
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  const Result runs = run_cli("verify", base_scenario(), "cli_runs", "--runs many");
  EXPECT_EQ(runs.code, 2) << runs.output;
  const Result resume = run_cli("verify", base_scenario(), "cli_resume", "--runs 2 --resume --quiet");
  EXPECT_EQ(resume.code, 2) << resume.output;
  EXPECT_NE(resume.output.find("--resume: needs --out"), std::string::npos) << resume.output;
  const Result two = run_cli("bounds", base_scenario(), "cli_two_files", std::string(SMCV_SOURCE_DIR) + "/scenarios");
  EXPECT_EQ(two.code, 2) << two.output;   // one positional too many
  const Result engine = run_cli("verify", base_scenario(), "cli_engine", "--runs 2 --engine simd --quiet");
  EXPECT_EQ(engine.code, 2) << engine.output;
  EXPECT_NE(engine.output.find("--engine"), std::string::npos) << engine.output;
  EXPECT_NE(engine.output.find("batched"), std::string::npos) << engine.output;   // the allowed values
}

// Both engines run a campaign and write the engine into the manifest; a campaign begun by one is not
// resumed by the other (its runs would be merged with another engine's).
TEST(CliBadInput, EnginesDoNotResumeEachOthersCampaigns) {
  const std::string out = std::string(::testing::TempDir()) + "engine_campaign";
  std::filesystem::remove_all(out);
  const Result scalar = run_cli("verify", base_scenario(), "engine_scalar", "--runs 2 --engine scalar --quiet --out " + out);
  EXPECT_EQ(scalar.code, 0) << scalar.output;
  std::ifstream manifest(out + "/manifest.json");
  const std::string text((std::istreambuf_iterator<char>(manifest)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"engine\": \"scalar\""), std::string::npos) << text;
  const Result resumed = run_cli("verify", base_scenario(), "engine_scalar", "--runs 4 --resume --quiet --out " + out);
  EXPECT_EQ(resumed.code, 2) << resumed.output;   // the default engine is batched
  EXPECT_NE(resumed.output.find("engine"), std::string::npos) << resumed.output;
}
TEST(CliBadInput, VersionAndDirectoryAsScenario) {
  const Result version = run_command("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.output.find("smcverify 0."), std::string::npos) << version.output;
  const Result dir = run_command(std::string("bounds ") + SMCV_SOURCE_DIR + "/scenarios");
  EXPECT_EQ(dir.code, 2) << dir.output;
  EXPECT_NE(dir.output.find("not a regular file"), std::string::npos) << dir.output;
}

// One exit-code contract: a run whose assumptions were violated verifies nothing (exit 2), with or
// without --allow-unsafe.
TEST(CliBadInput, AssumptionViolatedRunsExitTwo) {
  const std::string safety = base_scenario("prop21_safety.yaml");
  const Result sim = run_cli("simulate", safety, "unsafe_sim", "--b-m 0.4 --allow-unsafe");
  EXPECT_EQ(sim.code, 2) << sim.output;
  EXPECT_NE(sim.output.find("assumptions were violated"), std::string::npos) << sim.output;
  const Result ver = run_cli("verify", safety, "unsafe_verify", "--runs 2 --b-m 0.4 --allow-unsafe --quiet");
  EXPECT_EQ(ver.code, 2) << ver.output;
  EXPECT_NE(ver.output.find("2 run(s) had their assumptions violated"), std::string::npos) << ver.output;
}

// Hostile YAML: an alias bomb in the free-form thesis block and nesting 50 000 levels deep are
// rejected without exhausting memory or stack.
TEST(CliBadInput, AliasBombAndDeepNesting) {
  const std::string base = base_scenario();
  const std::string head = base.substr(0, base.find("thesis:"));
  std::string bomb = head + "thesis:\n  a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  char prev = 'a';
  for (char k = 'b'; k <= 'j'; prev = k++) {
    bomb += std::string("  ") + k + ": &" + k + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", *" : "*") + prev;
    bomb += "]\n";
  }
  expect_rejected(bomb, "alias_bomb", {"thesis.", "more than 100000 nodes"});
  expect_rejected(head + "thesis: " + std::string(50000, '[') + std::string(50000, ']') + "\n", "deep",
                  {"cannot read scenario"});
}

// Absurd work is refused before it starts, with the computed step count; --max-steps moves the limit.
TEST(CliBadInput, AbsurdWorkIsRejectedUpFront) {
  const Result tiny_dt = run_cli("simulate", replace(base_scenario(), "dt_s: 1.0e-4", "dt_s: 1.0e-12"), "dt_tiny");
  EXPECT_EQ(tiny_dt.code, 2) << tiny_dt.output;
  for (const char* w : {"simulation.dt_s = 1e-12", "1.2e+14 sampling steps", "--max-steps"})
    EXPECT_NE(tiny_dt.output.find(w), std::string::npos) << w << ": " << tiny_dt.output;
  const Result lowered = run_cli("verify", base_scenario(), "steps_lowered", "--runs 1 --quiet --max-steps 1000");
  EXPECT_EQ(lowered.code, 2) << lowered.output;
  EXPECT_NE(lowered.output.find("1.2e+06 sampling steps per simulated run exceed the limit 1000"), std::string::npos)
      << lowered.output;
  const Result years = run_cli("simulate", replace(base_scenario("prop21_safety.yaml"), "max_time_s: 60", "max_time_s: 3.2e7"),
                               "safety_years");
  EXPECT_EQ(years.code, 2) << years.output;
  EXPECT_NE(years.output.find("safety.max_time_s = 32000000: 6.4e+11 sampling steps"), std::string::npos) << years.output;
  expect_rejected(replace(base_scenario("cstr_filters.yaml"), "span_min: 60", "span_min: 5.0e7"), "cstr_span",
                  {"training.span_min", "sampling steps"}, "tune");
}

// A hypothesis that fails because of a scenario value names the value and its key, and what would
// satisfy it (a 150 kg payload against Psi_M = 10).
TEST(CliBadInput, AFailedHypothesisNamesTheScenarioValueAndTheRemedy) {
  std::string heavy = replace(base_scenario(), "payload: {mass_kg: 0, pick_at: A}", "payload: {mass_kg: 150, pick_at: A}");
  heavy = replace(heavy, "payload_kg: [0, 100]", "payload_kg: [0, 150]");
  const Result r = run_cli("bounds", heavy, "payload_150");
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* w : {"payload up to 150 kg", "sup |Psi_1| to 10.27", "Psi_M = 10 rad/s^2 (controller.Psi_M)",
                        "to satisfy it: controller.Psi_M >= 10.27"})
    EXPECT_NE(r.output.find(w), std::string::npos) << w << ": " << r.output;
  const Result safety = run_cli("bounds", replace(base_scenario("prop21_safety.yaml"), "b_m: 1.75", "b_m: 1.5"), "b_small_bounds");
  EXPECT_EQ(safety.code, 2) << safety.output;
  EXPECT_NE(safety.output.find("to satisfy it: safety.b_m >= 1.737"), std::string::npos) << safety.output;
}

// Every number printed in text carries its unit, the same unit as in the report and the JSON (SI).
TEST(Cli, PrintedNumbersCarryTheirSiUnit) {
  const Result robot = run_command("bounds " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml");
  for (const char* w : {"sigma_r_M 126.3577 rad/s", "er_M 0.00021211 rad", "|q'| <= 0.02966 rad/s", "assumed Psi_M = 10 rad/s^2"})
    EXPECT_NE(robot.output.find(w), std::string::npos) << w << ": " << robot.output;
  const Result safety = run_command("bounds " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop21_safety.yaml");
  for (const char* w : {"q'_M 0.0074 rad/s", "er_M 4.1927e-05 rad"})
    EXPECT_NE(safety.output.find(w), std::string::npos) << w << ": " << safety.output;
  for (const Result* r : {&robot, &safety}) EXPECT_EQ(r->output.find("deg"), std::string::npos) << r->output;
  // The run's figures are the engine's (pinned by the campaign tests); here only their units.
  const Result run = run_command("simulate " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml");
  for (const char* w : {R"(A->B: er_M reached after [0-9.]+ s)", R"(constraints .*margin [0-9.e+-]+ rad/s \(tolerance [0-9.e+-]+ rad/s)",
                        R"(er_M reached before tf .*margin [0-9.e+-]+ s \(tolerance [0-9.e+-]+ s)"})
    EXPECT_TRUE(std::regex_search(run.output, std::regex(w))) << w << ": " << run.output;
}

TEST(CliBadInput, AThesisHashThatIsNotAHash) {
  expect_rejected(replace(base_scenario(), "parameters_fnv1a: \"e25aef6deeabd466\"", "parameters_fnv1a: 42"), "thesis_hash",
                  {"thesis.parameters_fnv1a = 42", "16 lower-case hex digits"});
}

// At dt = 1 ms the a priori tolerances of the sigma_r and |q'| checks exceed their bounds: refused
// (exit 2, naming dt and the checks) unless --accept-coarse-dt, then marked in every verdict line.
TEST(CliBadInput, ChecksThatAreNotMeaningfulAtThisDtAreRefusedUnlessAccepted) {
  const std::string coarse = replace(base_scenario(), "dt_s: 1.0e-4", "dt_s: 1.0e-3");
  for (const char* command : {"simulate", "verify"}) {
    const Result r = run_cli(command, coarse, std::string("coarse_") + command, command == std::string("verify") ? "--runs 1 --quiet" : "");
    EXPECT_EQ(r.code, 2) << r.output;
    for (const char* w : {"simulation.dt_s = 0.001 s", "--accept-coarse-dt", "sigma_r domain (5.95): tolerance 0.1229 rad/s",
                          "|q'| bound (5.127): tolerance 0.1042 rad/s", "x the bound 0.02966 rad/s"})
      EXPECT_NE(r.output.find(w), std::string::npos) << w << ": " << r.output;
  }
  const Result accepted = run_cli("simulate", coarse, "coarse_accepted", "--accept-coarse-dt");
  EXPECT_NE(accepted.code, 2) << accepted.output;
  EXPECT_NE(accepted.output.find("NOT meaningful at this dt"), std::string::npos) << accepted.output;
  // At the thesis's dt every check is meaningful and nothing is printed about it.
  const Result fine = run_cli("simulate", base_scenario(), "fine_dt");
  EXPECT_EQ(fine.code, 0) << fine.output;
  EXPECT_EQ(fine.output.find("meaningful"), std::string::npos) << fine.output;
}

// Proposition 17's scenario resumed into Proposition 16's campaign directory.
TEST(CliBadInput, ResumeIntoAnotherScenariosDirectory) {
  const std::string dir = std::string(::testing::TempDir()) + "smcv_cli_resume";
  std::filesystem::remove_all(dir);
  std::string fast = replace(base_scenario(), "run_to_tf: true", "run_to_tf: false");
  // run_to_tf: false ends every move before tf: the claims after tf are not checked (--allow-unchecked).
  const Result first = run_cli("verify", fast, "resume_a", "--runs 2 --quiet --allow-unchecked --out " + dir);
  ASSERT_EQ(first.code, 0) << first.output;
  const Result again = run_cli("verify", fast, "resume_a", "--runs 2 --quiet --allow-unchecked --out " + dir);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("--resume continues it, --force starts over"), std::string::npos) << again.output;
  const Result other = run_cli("verify", base_scenario("prop17_B_to_C.yaml"), "resume_b",
                               "--runs 2 --quiet --resume --out " + dir);
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("belongs to another campaign (study:"), std::string::npos) << other.output;
}

// Nothing lost silently. A write that fails exits 2 naming the path and the reason.
TEST(CliBadInput, FailedWritesExitTwoNamingThePath) {
  const Result json = run_bounds(base_scenario(), "write_json", "--json /nonexistent/dir/x.json");
  EXPECT_EQ(json.code, 2) << json.output;
  EXPECT_NE(json.output.find("--json /nonexistent/dir/x.json: cannot write: No such file or directory"),
            std::string::npos) << json.output;
  const Result csv = run_cli("simulate", replace(base_scenario(), "run_to_tf: true", "run_to_tf: false"), "write_csv",
                             "--csv /nonexistent/dir/x.csv");
  EXPECT_EQ(csv.code, 2) << csv.output;
  EXPECT_NE(csv.output.find("--csv /nonexistent/dir/x.csv: cannot write"), std::string::npos) << csv.output;
  const Result out = run_cli("verify", base_scenario(), "write_out", "--runs 1 --quiet --out /proc/nope");
  EXPECT_EQ(out.code, 2) << out.output;
  EXPECT_NE(out.output.find("--out /proc/nope: cannot create the directory"), std::string::npos) << out.output;
}

// Verify uses the scenario's campaign.seed unless --seed says otherwise, and says which.
TEST(CliBadInput, VerifyUsesTheScenariosSeed) {
  const std::string fast = replace(base_scenario(), "run_to_tf: true", "run_to_tf: false");
  const Result own = run_cli("verify", fast, "seed_own", "--runs 1 --quiet --allow-unchecked --json -");
  ASSERT_EQ(own.code, 0) << own.output;
  EXPECT_NE(own.output.find("\"seed\": 16"), std::string::npos) << own.output;
  EXPECT_NE(own.output.find("\"seed_source\": \"campaign.seed\""), std::string::npos) << own.output;
  const Result given = run_cli("verify", fast, "seed_given", "--runs 1 --quiet --allow-unchecked --seed 5 --json -");
  EXPECT_NE(given.output.find("\"seed\": 5"), std::string::npos) << given.output;
  EXPECT_NE(given.output.find("\"seed_source\": \"--seed\""), std::string::npos) << given.output;
}

// Typos get help.
TEST(CliBadInput, TyposGetTheNearestKeyTabsAndSubcommandsAreNamed) {
  expect_rejected(replace(base_scenario(), "mu_alpha: 35", "mu_alhpa: 35"), "did_you_mean",
                  {"controller.mu_alhpa: unknown key, did you mean `mu_alpha`?"});
  expect_rejected(replace(base_scenario(), "  mu_r: 75", "\tmu_r: 75"), "tab",
                  {":12: tab characters are not allowed in YAML indentation"});
  const Result sub = run_cli("simulat", base_scenario(), "subcommand");
  EXPECT_EQ(sub.code, 2) << sub.output;
  EXPECT_NE(sub.output.find("'simulat' is not a subcommand, did you mean `simulate`?"), std::string::npos) << sub.output;
  EXPECT_NE(sub.output.find("subcommands: bench, bounds, compare, design, falsify, reach, report, schema, simulate, tune, verify"),
            std::string::npos) << sub.output;
  const Result flag = run_cli("verify", base_scenario(), "flag", "--thread 1");
  EXPECT_EQ(flag.code, 2) << flag.output;
  EXPECT_NE(flag.output.find("verify --thread: unknown option, did you mean `--threads`?"), std::string::npos) << flag.output;
  EXPECT_EQ(flag.output.find("--shard"), std::string::npos) << "help for an option not at fault: " << flag.output;
  const Result missing = run_command("bounds /nonexistent/scenario.yaml");
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/scenario.yaml: cannot read scenario: no such file"), std::string::npos)
      << missing.output;
}

// `--budget 0` is not silently the full budget; a small budget warns and names the
// scenario's own counts.
TEST(CliBadInput, TuneBudgetZeroIsRejectedAndASmallOneWarns) {
  std::string small = replace(base_scenario("cstr_filters.yaml"), "models: 5", "models: 1");
  small = replace(small, "realizations: 100", "realizations: 2");
  small = replace(small, "span_min: 60", "span_min: 2");
  const Result zero = run_cli("tune", small, "budget_zero", "--budget 0 --quiet");
  EXPECT_EQ(zero.code, 2) << zero.output;
  EXPECT_NE(zero.output.find("--budget = 0"), std::string::npos) << zero.output;
  const Result tiny = run_cli("tune", small, "budget_tiny", "--budget 3 --quiet");
  EXPECT_EQ(tiny.code, 0) << tiny.output;
  EXPECT_NE(tiny.output.find("far from converged (the scenario's own counts: EKF 3700, SVSF 4400, RF 1500, CA 9600)"),
            std::string::npos) << tiny.output;
}

// Chapter 4, the model-free study: every bad value names its field, value, rule and equation.
TEST(CliBadInput, ModelFreeParametersOutsideTheirDomains) {
  const std::string s = base_scenario("three_tank.yaml");
  auto rejected = [&](const std::string& from, const std::string& to, const std::string& name,
                      const std::vector<std::string>& words) {
    expect_rejected(replace(s, from, to), name, words, "compare");
  };
  rejected("{type: PC, np: 10, nc: 9}", "{type: PC, np: 10, nc: 10}", "mf_nc", {"controllers[1]", "nc < np", "nc = 10", "(4.29)"});
  rejected("{type: PC, np: 10, nc: 9}", "{type: PC, np: 0, nc: 9}", "mf_np", {"controllers[1].np = 0", "[1, 10000]", "(4.29)"});
  rejected("slack_weight: 5}", "slack_weight: -5}", "mf_w", {"slack_weight", "-5", ">= 0", "(B.4)"});
  rejected("P0: 1.0e10", "P0: 0", "mf_p0", {"identification.P0 = 0", "positive definite", "(4.14)"});
  rejected("beta: 0.01", "beta: -0.01", "mf_beta", {"identification", "beta", "(4.17)"});
  rejected("R_cont: 1 ", "R_cont: 0 ", "mf_r", {"predictive.R_cont = 0", "> 0", "(4.29)"});
  rejected("Q_cont: 1 ", "Q_cont: -1 ", "mf_q", {"predictive.Q_cont = -1", ">= 0", "(4.29)"});
  rejected("Q_max_m3_s: 1.0e-4", "Q_max_m3_s: -1.0e-4", "mf_qmax", {"plant.Q_max_m3_s = -0.0001 m^3/s", "> 0", "Table 4.1"});
  rejected("{type: PC, np: 20, nc: 19}", "{type: PC, np: 10, nc: 9}", "mf_dup", {"controllers[2]", "PC np=10", "twice"});
  rejected("{type: min-LS}", "{type: LQR}", "mf_type", {"controllers[0].type", "LQR", "min-LS or PC"});
  rejected("solver: active_set ", "solver: simplex ", "mf_solver", {"predictive.solver", "simplex", "bleic"});
  rejected("{start_s: 600, span_s: 900}", "{start_s: 600, span_s: 1000}", "mf_free", {"free_run.start_s", "run_s = 1500", "Fig. 4.4a"});
  rejected("Ts_s: 1\n", "Ts_s: 1.0e-9\n", "mf_work", {"experiment.training_s", "exceed the limit", "--max-steps"});
  rejected("solver: active_set ", "solver: quickqp ", "mf_quick", {"controllers[11]", "solver quickqp takes box constraints only", "(B.6)"});
  rejected("b_m3_s: 1.5e-4}, solver: bleic", "b_m3_s: 1.5e-4}, solver: active_set", "mf_active",
           {"controllers[12]", "solver active_set takes box constraints only", "(4.35)"});
}

// A short run of the compare command: every listed controller appears with its figures of merit,
// the constrained one with its largest constrained output, and the thesis values are not compared
// (the parameters are not the thesis's).
TEST(Cli, CompareListsEveryControllerOnAShortRun) {
  std::string s = replace(base_scenario("three_tank.yaml"), "training_s: 5000", "training_s: 500");
  s = replace(s, "run_s: 1500", "run_s: 200");
  s = replace(s, "free_run: {start_s: 600, span_s: 900}", "free_run: {start_s: 100, span_s: 100}");
  const auto from = s.find("controllers:\n"), to = s.find("thesis:\n");
  s = s.substr(0, from) + "controllers:\n  - {type: min-LS}\n  - {type: PC, np: 5, nc: 4}\n"
      "  - {type: PC, np: 5, nc: 4, constraint: {output: 3, max_m: 0.05, slack_weight: 100}}\n" + s.substr(to);
  const std::string json = std::string(::testing::TempDir()) + "compare.json";
  const Result r = run_cli("compare", s, "mf_short", "--quiet --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream f(json);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string j = ss.str();
  for (const char* key : {"\"min-LS\"", "\"PC np=5\"", "\"PC np=5 h3<=0.05 w=100\"", "\"mean_e2\"", "\"mean_u2\"",
                          "\"switchings\"", "\"max_constrained_output\"", "\"identification\"", "\"weights\": 33",
                          "\"final_weight_change\"", "\"free_run\"", "\"different parameters\""})
    EXPECT_NE(j.find(key), std::string::npos) << key << " missing in " << j;
  EXPECT_NE(r.output.find("PC np=5 h3<=0.05 w=100"), std::string::npos) << r.output;
  // The figures, not only their keys: each within what the scenario allows before the run (levels and
  // references in [0, h_max = 0.6 m], two pumps in [0, Q_max = 1e-4 m^3/s]: 0 < mean e^2 <= 2 h_max^2,
  // 0 < mean u^2 <= 2 Q_max^2), the constrained output's largest value inside [0, h_max], and each printed
  // line the JSON's figure to its six digits.
  const auto parsed = nlohmann::json::parse(j);
  ASSERT_EQ(parsed["controllers"].size(), 3u);
  for (const auto& c : parsed["controllers"]) {
    const double e2 = c["mean_e2"].get<double>(), u2 = c["mean_u2"].get<double>();
    EXPECT_GT(e2, 0) << c["name"];
    EXPECT_LE(e2, 2 * 0.6 * 0.6) << c["name"];
    EXPECT_GT(u2, 0) << c["name"];
    EXPECT_LE(u2, 2 * 1e-4 * 1e-4) << c["name"];
    EXPECT_EQ(c["failed_solves"], 0) << c["name"];
    EXPECT_NE(r.output.find(fmt::format("mean e^2 {:.6g} m^2", e2)), std::string::npos) << c["name"] << ": " << r.output;
    EXPECT_NE(r.output.find(fmt::format("mean u^2 {:.6g} m^6/s^2", u2)), std::string::npos) << c["name"] << ": " << r.output;
  }
  const double h3 = parsed["controllers"][2]["max_constrained_output"].get<double>();
  EXPECT_GT(h3, 0);
  EXPECT_LE(h3, 0.6);
}

// Section 4.2's CSTR study: bad values name their field, value, rule and equation.
TEST(CliBadInput, CmSmcParametersOutsideTheirDomains) {
  const std::string s = base_scenario("cstr_cm_smc.yaml");
  auto rejected = [&](const std::string& from, const std::string& to, const std::string& name,
                      const std::vector<std::string>& words) {
    expect_rejected(replace(s, from, to), name, words, "compare");
  };
  rejected("psi: 0.5", "psi: 0", "cm_psi", {"cm_smc", "psi = 0", "> 0", "Algorithm 1"});
  rejected("kappa: 10, k0: 20}            # (4.89)", "kappa: -1, k0: 20}", "cm_kappa", {"cm_smc", "kappa = -1", "(4.66)"});
  rejected("p: 1,", "p: -1,", "cm_p", {"cm_smc", "p = -1", "(4.67)"});
  rejected("xi: 10,", "xi: 0,", "cm_xi", {"cm_smc", "xi = 0", "(4.68)"});
  rejected("nc: 19", "nc: 20", "cm_nc", {"predictive", "nc < np", "(4.29)"});
  rejected("R_cont: 0.001", "R_cont: 0", "cm_r", {"predictive.R_cont = 0", "> 0", "(4.29)"});
  rejected("P0: 1.0e10", "P0: -1", "cm_p0", {"identification.P0 = -1", "(4.14)"});
  rejected("u_max_K: 50", "u_max_K: -50", "cm_umax", {"predictive.u_max_K = -50", "> 0", "(4.76)"});
  rejected("lambda: 0.05", "lambda: 0", "cm_lambda", {"sliding.lambda = 0", "(4.82)"});
  rejected("concentration: mol/m3", "concentration: ppm", "cm_unit", {"units.concentration", "ppm", "mol/l or mol/m3"});
  rejected("[CM-SMC, A-SMC, Huang-ASMC, PC]", "[CM-SMC, CM-SMC]", "cm_dup", {"controllers[1]", "twice"});
  rejected("[CM-SMC, A-SMC, Huang-ASMC, PC]", "[CM-SMC, LQR]", "cm_name", {"controllers[1]", "LQR", "CM-SMC, A-SMC"});
  rejected("{until_min: 8, value_mol_l: 0.75}", "{until_min: 3, value_mol_l: 0.75}", "cm_ref",
           {"references[1].until_min = 3", "previous", "(4.94)"});
  rejected("box_x2_K: [290, 350]", "box_x2_K: [0, 350]", "cm_box", {"theorem6", "0 < x2_lo", "(4.93)"});
  rejected("substeps: 100", "substeps: 100000", "cm_work", {"timing", "exceed the limit", "--max-steps"});
}

// Chapter 2's study: its campaigns run in memory; options that would write or split one are refused.
TEST(CliBadInput, SlidingMethodsRefusesCampaignFilesAndBadRuns) {
  const std::string s = base_scenario("sliding_methods.yaml");
  Result r = run_cli("verify", s, "sm_out", "--runs 2 --out /tmp/x");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out, --shard, --resume and --force do not apply"), std::string::npos) << r.output;
  r = run_cli("verify", s, "sm_runs", "--runs 0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--runs"), std::string::npos) << r.output;
  r = run_cli("verify", replace(s, "runs: 20", "runs: 0"), "sm_scen", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("campaign.runs = 0: must be an integer in [1, 10000]"), std::string::npos) << r.output;
  // Super-twisting gains outside the Lyapunov condition: alpha gamma_m = 0.4 < |Psi'| bound 1.
  r = run_cli("verify", replace(s, "alpha: 4", "alpha: 0.5"), "sm_sta", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* part : {"super-twisting Lyapunov condition", "alpha = 0.5", "must be > 0", "super_twisting.alpha above"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  r = run_cli("verify", replace(s, "gamma_M: 1.25", "gamma_M: 0.5"), "sm_gam", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("super_twisting.gamma_M = 0.5: must be >= super_twisting.gamma_m = 0.8 (2.132)"), std::string::npos) << r.output;
  r = run_cli("verify", replace(s, "ftsm_gamma: [0.5, 0.9]", "ftsm_gamma: [0.5, 1.2]"), "sm_ftsm", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("terminal.ftsm_gamma[1] = 1.2: must be in (0, 1) (2.138)"), std::string::npos) << r.output;
  r = run_cli("verify", replace(s, "chain_gamma0: [0.7, 0.95]", "chain_gamma0: [0.6, 0.95]"), "sm_chain", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("terminal.chain_gamma0[0] = 0.6: must be in (2/3, 1) (2.144)"), std::string::npos) << r.output;
  r = run_cli("verify", s, "sm_ok", "--runs 2 --json -");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"equation\": \"(2.39)\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("super-twisting (2.132)-(2.134)"), std::string::npos) << r.output;
}

// Section 5.1.1's study: Incremona's gain below (5.10)'s rule, a comparison start outside S_I, and the
// compare JSON names the two controllers.
TEST(CliBadInput, IncremonaNamesItsRulesAndComparesTheTwoControllers) {
  const std::string s = base_scenario("incremona.yaml");
  Result r = run_cli("verify", replace(s, "alpha: 4.0", "alpha: 1.0"), "inc_alpha", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("alpha > Psi_M / Gamma_m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(5.10)"), std::string::npos) << r.output;
  r = run_cli("compare", replace(s, "sigma1_0: 0.8", "sigma1_0: 0.99\n  sigma2_x: 1"), "inc_key", "");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run_cli("compare", replace(replace(s, "sigma1_0: 0.8", "sigma1_0: 0.9"), "sigma2_0: 0.0", "sigma2_0: 1.4"), "inc_si", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("domain of attraction S_I"), std::string::npos) << r.output;
  r = run_cli("compare", s, "inc_ok", "--json -");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"name\": \"Incremona\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"name\": \"Algorithm 3\""), std::string::npos) << r.output;
  r = run_cli("verify", s, "inc_v", "--runs 3 --json -");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"left_box\": 0"), std::string::npos) << r.output;
}

// Section 2.2's study: an unobservable pair, a failed matching condition, an infeasible LMI, an unstable
// invariant zero, differentiator parameters out of range: each exits 2 naming the rank, zero, solver
// status or field; simulate runs the named examples.
// simulate's settling line says when an error stays below 1e-3 of its start, and says so when it never
// does within the run (Utkin ends at 1.9e-3 of its start): never a time it did not reach.
TEST(CliBadInput, SlidingObserversSettlingIsStatedOnlyWhenReached) {
  const Result r = run_command("simulate " + std::string(SMCV_SOURCE_DIR) + "/scenarios/sliding_observers.yaml");
  EXPECT_EQ(r.code, 0) << r.output;
  const auto line = [&](const std::string& who) {
    const auto at = r.output.find(who);
    return at == std::string::npos ? std::string() : r.output.substr(at, r.output.find('\n', at) - at);
  };
  EXPECT_NE(line("Utkin").find("not below 1e-3 of its start by the run's end"), std::string::npos) << r.output;
  EXPECT_NE(line("Edwards-Spurgeon").find("below 1e-3 of its start from t = "), std::string::npos) << r.output;
  EXPECT_EQ(line("Edwards-Spurgeon").find("not below"), std::string::npos) << r.output;
}

TEST(CliBadInput, SlidingObserversNameTheConditionThatFailed) {
  const std::string s = base_scenario("sliding_observers.yaml");
  Result r = run_cli("simulate", replace(s, "C: [[1, 0, 0], [0, 0, 1]]", "C: [[0, 1, 0], [0, 0, 1]]"), "so_unobs", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("(A, C) observable: rank [C; CA; ...; CA^2] = 2, must be n = 3"), std::string::npos) << r.output;
  r = run_cli("simulate", replace(s, "M: [[0], [0], [2]]", "M: [[0], [1], [0]]"), "so_match", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("rank(C M) = 0, must be q = 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(2.173)"), std::string::npos) << r.output;
  // x1' = x1 reaches the outputs only through x3, which B drives: an invariant zero at +1. The LMI of
  // Walcott-Zak has no solution (CSDP's status named) and Edwards-Spurgeon's (2.174) fails.
  const std::string nmp = replace(replace(replace(replace(s, "A: [[0, 1, 0], [0, -10, 1], [0, -0.02, -2]]", "A: [[1, 0, 0], [0, -1, 0], [1, 1, -2]]"),
                                                  "B: [[0], [0], [2]]", "B: [[0], [0], [1]]"),
                                          "C: [[1, 0, 0], [0, 0, 1]]", "C: [[0, 0, 1], [0, 1, 0]]"),
                                  "M: [[0], [0], [2]]", "M: [[0], [0], [1]]");
  r = run_cli("simulate", replace(nmp, "observers: [utkin, walcott_zak, edwards_spurgeon]", "observers: [utkin, walcott_zak]"), "so_sdp", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("CSDP returned"), std::string::npos) << r.output;
  r = run_cli("simulate", replace(nmp, "observers: [utkin, walcott_zak, edwards_spurgeon]", "observers: [edwards_spurgeon]"), "so_zero", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("invariant zeros of (A, M, C): {1"), std::string::npos) << r.output;
  expect_rejected(replace(s, "orders: [1, 2, 3, 4, 5]", "orders: [1, 6]"), "so_order", {"differentiator.orders[1] = 6", "in [1, 5]", "(2.185)-(2.188)"}, "simulate");
  expect_rejected(replace(s, "  L: 1 ", "  L: 0 "), "so_L", {"differentiator.L", "(2.184)"}, "simulate");
  expect_rejected(replace(s, "lambda: [1.1, 1.5, 2, 3, 5, 8]", "lambda: [1.1, -1.5, 2, 3, 5, 8]"), "so_lambda", {"differentiator.lambda[1]", "> 0"}, "simulate");
  expect_rejected(replace(s, "taus: [0.02, 0.01", "taus: [0.01, 0.01"), "so_taus", {"differentiator.taus", "distinct"}, "simulate");
  expect_rejected(replace(s, "observers: [utkin,", "observers: [luenberger,"), "so_name", {"observers[0]", "luenberger"}, "simulate");
  expect_rejected(replace(s, "B: [[0], [0], [2]]", "B: [[0], [0, 1], [2]]"), "so_rows", {"system.B[1]", "one length"}, "simulate");
  r = run_cli("simulate", s, "so_ok", "--json -");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"observer\": \"Edwards-Spurgeon (DC motor)\""), std::string::npos) << r.output;
  r = run_cli("bounds", s, "so_bounds", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("simulate"), std::string::npos) << r.output;
}

// The named system's observer designs are read from `designs:`: a design outside its rule names the
// key, value, unit, rule and equation; a changed Utkin gain changes Utkin's trace and no other.
TEST(CliBadInput, ObserverDesignsAreTheScenarios) {
  const std::string s = base_scenario("sliding_observers.yaml");
  Result r = run_cli("simulate", replace(s, "utkin_pole: -3", "utkin_pole: 0.5"), "so_pole", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("designs.utkin_pole = 0.5 1/s: must be < 0 1/s (2.161)-(2.162)"), std::string::npos) << r.output;
  const Result shipped = run_cli("simulate", s, "so_shipped", "");
  const Result faster = run_cli("simulate", replace(s, "utkin_rho_factor: 3", "utkin_rho_factor: 6"), "so_rho", "");
  ASSERT_EQ(shipped.code, 0) << shipped.output;
  ASSERT_EQ(faster.code, 0) << faster.output;
  auto line = [](const std::string& out, const std::string& start) { return out.substr(out.find(start), out.find('\n', out.find(start)) - out.find(start)); };
  EXPECT_NE(line(shipped.output, "Utkin"), line(faster.output, "Utkin"));
  EXPECT_EQ(line(shipped.output, "Walcott-Zak"), line(faster.output, "Walcott-Zak"));
}

// The linear methods' designs come from `linear:`: a sampling time outside its rule names key, value,
// unit and rule; a larger disturbance bound xi_M resizes the gains, so the checks' worst ratios change.
TEST(CliBadInput, LinearMethodDesignsAreTheScenarios) {
  const std::string s = base_scenario("sliding_methods.yaml");
  Result r = run_cli("verify", replace(s, "  dt_s: 2.0e-4", "  dt_s: 0.5"), "sm_dt", "--runs 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("linear.dt_s = 0.5 s: must be in [1e-06, 0.01] s"), std::string::npos) << r.output;
  const Result shipped = run_cli("verify", s, "sm_lin0", "--runs 2 --quiet --json -");
  const Result larger = run_cli("verify", replace(s, "  xi_M: 0.5 ", "  xi_M: 1.5 "), "sm_lin1", "--runs 2 --quiet --json -");
  ASSERT_EQ(shipped.code, 0) << shipped.output;
  ASSERT_EQ(larger.code, 0) << larger.output;
  auto worst_of = [](const std::string& out, const std::string& method) {
    const auto j = nlohmann::json::parse(out.substr(out.find('{'), out.rfind('}') - out.find('{') + 1));
    for (const auto& c : j["checks"])
      if (c["method"].get<std::string>().rfind(method, 0) == 0) return c["worst_ratio"].dump();
    return std::string("none");
  };
  EXPECT_NE(worst_of(shipped.output, "unit vector"), worst_of(larger.output, "unit vector"));
  EXPECT_EQ(worst_of(shipped.output, "MIMO relay"), worst_of(larger.output, "MIMO relay"));   // not a linear design
}

// Every Chapter 2 design in the scenario is checked by its own rule.
TEST(CliBadInput, ChapterTwoDesignsAreCheckedByTheirRules) {
  const std::string s = base_scenario("sliding_methods.yaml");
  for (const auto& [from, to, message] : std::initializer_list<std::array<const char*, 3>>{
           {"  alpha: 0.7                    # (2.154), in (0, 1)", "  alpha: 1.5", "edwards_shtessel.alpha = 1.5: must be in (0, 1) (2.154)"},
           {"gamma: 0.7, eta: 0.5", "gamma: 1.2, eta: 0.5", "robot_fast_terminal.gamma = 1.2: must be in (0, 1) (2.138)"},
           {"relay: {dt_s: 1.0e-5}", "relay: {dt_s: 1}", "relay.dt_s = 1 s: must be in [1e-07, 0.001] s"},
           {"  t_end_s: 10", "  t_end_s: 1000", "edwards_shtessel.t_end_s = 1000 s: must be <= 1e7 dt_s"}}) {
    const Result r = run_cli("verify", replace(s, from, to), "sm_rule", "--runs 2");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << "\n" << r.output;
  }
}

namespace {

// A plant written in the scenario file through the command line: an expression error exits 2 naming the
// key, the expression and the column; design refuses an unknown objective and an --out that is its input,
// and writes a scenario that verify then passes; verify --junit writes one case per claim.
TEST(CliBadInput, PlantFilesDesignAndJunitThroughTheCommandLine) {
  const std::string file = std::string(SMCV_SOURCE_DIR) + "/scenarios/plant_crane.yaml";
  const std::string text = base_scenario("plant_crane.yaml");
  const Result typo = run_cli("bounds", replace(text, "g: \"1/(M + m*sin(theta)^2)\"", "g: \"1/(M + m*sin(thta)^2)\""), "plant_typo");
  EXPECT_EQ(typo.code, 2) << typo.output;
  EXPECT_NE(typo.output.find("plant.states[1].g = '1/(M + m*sin(thta)^2)': unknown symbol 'thta'"), std::string::npos) << typo.output;
  EXPECT_NE(typo.output.find("at column 14"), std::string::npos) << typo.output;
  const Result objective = run_command("design " + file + " --minimize speed");
  EXPECT_EQ(objective.code, 2) << objective.output;
  EXPECT_NE(objective.output.find("--minimize 'speed': must be tf (5.121) or er_M (5.118)"), std::string::npos) << objective.output;
  const Result same = run_command("design " + file + " --out " + file);
  EXPECT_EQ(same.code, 2) << same.output;
  EXPECT_NE(same.output.find("is the input"), std::string::npos) << same.output;
  const std::string out = std::string(::testing::TempDir()) + "plant_designed.yaml";
  const Result designed = run_command("design " + file + " --budget 40 --confirm-runs 4 --out " + out);
  EXPECT_EQ(designed.code, 0) << designed.output;
  EXPECT_NE(designed.output.find("designed:"), std::string::npos) << designed.output;
  const std::string junit = std::string(::testing::TempDir()) + "plant_designed.xml";
  const Result verified = run_command("verify " + out + " --runs 4 --quiet --junit " + junit);
  EXPECT_EQ(verified.code, 0) << verified.output;
  std::ifstream in(junit);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("constraints (5.31)-(5.32)"), std::string::npos) << xml;
  EXPECT_NE(xml.find("|er| &lt;= er_M (5.118)"), std::string::npos) << xml;
}

// reach on the plant file: proved over a short horizon, the model it proves named; refused without a
// reach block and for the relay (exit 2).
TEST(CliBadInput, PlantFileReachProvesAShortHorizonAndNamesWhatItNeeds) {
  const std::string file = std::string(SMCV_SOURCE_DIR) + "/scenarios/plant_crane.yaml";
  const Result proved = run_command("reach " + file + " --steps 40 --quiet");
  EXPECT_EQ(proved.code, 0) << proved.output;
  EXPECT_NE(proved.output.find("constraint (5.31)-(5.32) proved for 40 of 40 steps"), std::string::npos) << proved.output;
  EXPECT_NE(proved.output.find("the plant between samples under the held input"), std::string::npos) << proved.output;
  const std::string text = base_scenario("plant_crane.yaml");
  const std::string without = text.substr(0, text.find("# The constrained phase"));
  const Result none = run_cli("reach", without, "plant_no_reach");
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("reach needs a reach: block"), std::string::npos) << none.output;
}

// design on the robot: refused without a torque limit (exit 2 naming robot.tau_max_Nm), a non-positive
// limit refused by its rule, and on Proposition 16's move with a limit it writes a scenario that verify
// confirms.
TEST(CliBadInput, RobotDesignNeedsATorqueLimitAndWritesAScenarioVerifyConfirms) {
  const Result none = run_command("design " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml --budget 4");
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("design needs robot.tau_max_Nm"), std::string::npos) << none.output;
  const std::string text = base_scenario("prop16_design.yaml");
  const Result zero = run_cli("design", replace(text, "tau_max_Nm: [5000, 5000]", "tau_max_Nm: [5000, 0]"), "robot_tau_zero");
  EXPECT_EQ(zero.code, 2) << zero.output;
  EXPECT_NE(zero.output.find("robot.tau_max_Nm"), std::string::npos) << zero.output;
  const std::string out = std::string(::testing::TempDir()) + "robot_designed.yaml";
  const Result designed =
      run_command("design " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_design.yaml --budget 30 --confirm-runs 4 --out " + out);
  EXPECT_EQ(designed.code, 0) << designed.output;
  EXPECT_NE(designed.output.find("designed:       tf <="), std::string::npos) << designed.output;
  const Result verified = run_command("verify " + out + " --runs 4 --quiet");
  EXPECT_EQ(verified.code, 0) << verified.output;
}

// bench on the robot: the three steps timed with the scenario's parameters, the controller's and the
// closed loop's steps without an allocation (the suite's rule for step functions, seen through the
// executable's counting operator new); a kind without a controller to time is refused naming the ones
// it supports.
TEST(CliBadInput, BenchTimesTheScenariosStepsAndTheyDoNotAllocate) {
  const Result r = run_command("bench " + std::string(SMCV_SOURCE_DIR) + "/scenarios/prop16_A_to_B.yaml --repetitions 1 --min-time 0.01 --json -");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{'), r.output.rfind('}') - r.output.find('{') + 1));
  ASSERT_EQ(j["steps"].size(), 3u);
  EXPECT_EQ(j["steps"][0]["name"], "controller step");
  EXPECT_EQ(j["steps"][2]["name"], "campaign run-step");
  for (const auto& s : j["steps"]) EXPECT_GT(s["median_ns"].get<double>(), 0) << s["name"];
  for (int k : {0, 1}) {
    const auto& a = j["steps"][k]["allocations_per_step"];
    if (a.is_null()) continue;   // an executable built with ASan does not count (analysis/cli/count_allocations.hpp)
    EXPECT_EQ(a.get<double>(), 0) << j["steps"][k]["name"];
  }
  const Result none = run_command("bench " + std::string(SMCV_SOURCE_DIR) + "/scenarios/three_tank.yaml");
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("does not support `smcverify bench`"), std::string::npos) << none.output;
}

}  // namespace
