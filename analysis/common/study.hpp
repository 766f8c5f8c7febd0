#pragma once
// One study = one family of scenario files (`kind:`) with the subcommands it supports. The CLI and
// the report dispatch through the registry (analysis/studies/registry.hpp); a study provides the
// handlers it supports and leaves the others empty.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/scenario_schema.hpp"

namespace smcv::analysis {

// Work limit of one simulated run, raised explicitly with --max-steps (a hostile or mistyped file,
// dt_s: 1e-12 or a horizon of years, is rejected before any work).
inline constexpr long long kDefaultMaxSteps = 100000000;

// Throws core::InvalidParameter naming `fields` (the scenario keys that set the work) and the computed
// step count when `steps` exceeds `max_steps`.
void require_steps(const std::string& fields, double steps, long long max_steps);

// What the command line gave, one struct per subcommand; each holds the flags its subcommand takes.
struct CommonArgs {
  std::string scenario;                 // the scenario file
  std::string json;                     // --json FILE, "-" for stdout
  bool progress = true;                 // not --quiet
  long long max_steps = kDefaultMaxSteps;   // --max-steps: sampling steps one simulated run may take
};
// --b-m: a safety scenario's stop-zone size instead of safety.b_m; --allow-unsafe: run although b
// violates (5.228) (a safety scenario) or the plant's bounds exceed the law's (5.34) (a SISO scenario),
// a variant the claims do not cover.
struct BoundsArgs : CommonArgs {
  std::optional<double> b_m;
  bool allow_unsafe = false;
};
struct SimulateArgs : CommonArgs {
  std::string csv;                      // --csv FILE
  std::optional<double> b_m;
  bool allow_unsafe = false;
  bool accept_coarse_dt = false;        // run checks whose tolerance exceeds the bound
};
struct VerifyArgs : CommonArgs {
  std::string junit;                    // --junit FILE: JUnit XML (junit.hpp)
  CampaignOptions campaign;             // --runs, --threads, --shard, --out, --resume, --force, --engine
  std::optional<unsigned long long> seed;   // --seed; default: the scenario's campaign.seed
  bool allow_unchecked = false;         // a claim no run checked does not make it exit 2
  std::optional<double> b_m;
  bool allow_unsafe = false;
  bool accept_coarse_dt = false;
};
struct TuneArgs : CommonArgs {
  std::optional<int> budget;            // >= 1; absent: the scenario's budgets
  int threads = 2;
  std::string noise_reading = "stated"; // stated | alt
};
struct CompareArgs : CommonArgs {
  int threads = 2;
};
struct FalsifyArgs : CommonArgs {
  std::optional<int> budget;            // required (falsify_budget)
  std::optional<unsigned long long> seed;
  std::string algorithm = "esch";
  std::optional<double> b_m;
  bool allow_unsafe = false;
  bool accept_coarse_dt = false;
};
// design: search the controller's parameters for the smallest certified bound (`minimize`: tf or er_M).
struct DesignArgs : CommonArgs {
  std::string minimize = "tf";          // tf | er_M
  std::optional<int> budget;            // candidates the search evaluates (default 300)
  std::optional<unsigned long long> seed;
  int confirm_runs = 64;                // --confirm-runs: the campaign that checks the best candidate
  std::string out;                      // --out FILE: the scenario with the best parameters
};
struct BenchArgs : CommonArgs {
  int repetitions = 5;                  // --repetitions: medians and spreads over these
  double min_time_s = 0.1;              // --min-time: each repetition runs at least this long
};
struct ReachArgs : CommonArgs {
  std::optional<long long> steps;       // >= 1; absent: the scenario's horizon
  double max_memory_bytes = 0;          // 0: a quarter of the machine's memory
  bool allow_unsafe = false;
};

// For a study whose verify runs its campaign in memory: refuses --out, --shard, --resume and --force
// (naming `kind`) and a --runs outside [1, 10000] (naming `what` the runs are).
void require_in_memory_campaign(const VerifyArgs& o, const std::string& kind, const char* what);

// falsify --budget: required, in [1, kMaxFalsifyBudget] (each simulation is a whole run), else
// core::InvalidParameter naming it.
inline constexpr int kMaxFalsifyBudget = 100000;
int falsify_budget(const FalsifyArgs& o);

// What a report section needs besides its scenario file.
struct ReportContext {
  int runs = 32;                        // campaign runs per scenario
  bool progress = true;
  std::filesystem::path fig_dir;        // figures are written here
  long long max_steps = kDefaultMaxSteps;
  Engine engine = Engine::kBatched;     // --engine: the robot campaigns' engine
};

class Document;   // analysis/report/document.hpp

struct Study {
  template <class Args>
  using Command = std::function<int(const Args&)>;   // returns the exit code
  std::string kind;                     // the scenario files' `kind:`
  std::string title;                    // thesis section, one line
  std::vector<std::string> builtin_scenarios;   // file names in the scenario folder, in report order
  // Empty: not supported.
  Command<BoundsArgs> bounds;
  Command<SimulateArgs> simulate;
  Command<VerifyArgs> verify;
  Command<TuneArgs> tune;
  Command<CompareArgs> compare;
  Command<FalsifyArgs> falsify;
  Command<ReachArgs> reach;
  Command<DesignArgs> design;
  Command<BenchArgs> bench;
  // Reads a scenario file and runs every check that comes before work (the work limit `max_steps`
  // included), as each subcommand does; throws core::InvalidParameter on any bad input. The fuzzer
  // calls it for every registered study.
  std::function<void(const std::string& path, long long max_steps)> validate;
  // Every key of the study's scenario files, declared once (`smcverify schema`, docs/scenarios/).
  std::function<const schema::Section&()> schema;
  // The report's section for one scenario file: its JSON carries `kind` and `claims` (section_claims.hpp,
  // every claim the section states: the overview, JUnit and the report's exit code come from them);
  // raises `exit_code` only for what is not a claim (a failed hypothesis, the nominal run).
  std::function<nlohmann::json(const std::string& path, const ReportContext& ctx, int& exit_code)> report_section;
  // The section's body (after its heading) as document blocks, from its JSON alone.
  std::function<void(const nlohmann::json& section, Document& doc)> report_document;

  // The subcommands with a handler, in CLI order ("report" when it has a section).
  std::vector<std::string> subcommands() const;
  // `handler`, the study's handler of subcommand `name`; throws core::InvalidParameter naming the
  // subcommands it supports when it has none.
  template <class Args>
  const Command<Args>& command(const Command<Args>& handler, const std::string& name) const {
    if (!handler) refuse(name);
    return handler;
  }
  [[noreturn]] void refuse(const std::string& name) const;
};

}  // namespace smcv::analysis
