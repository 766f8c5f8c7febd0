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

namespace smcv::analysis {

// Work limit of one simulated run, raised explicitly with --max-steps (a hostile or mistyped file,
// dt_s: 1e-12 or a horizon of years, is rejected before any work).
inline constexpr long long kDefaultMaxSteps = 100000000;

// Throws core::InvalidParameter naming `fields` (the scenario keys that set the work) and the computed
// step count when `steps` exceeds `max_steps`.
void require_steps(const std::string& fields, double steps, long long max_steps);

struct CommandOptions;

// For a study whose verify runs its campaign in memory: refuses --out, --shard, --resume and --force
// (naming `kind`) and a --runs outside [1, 10000] (naming `what` the runs are).
void require_in_memory_campaign(const CommandOptions& o, const std::string& kind, const char* what);

// falsify --budget: required, in [1, kMaxFalsifyBudget] (each simulation is a whole run), else
// core::InvalidParameter naming it.
inline constexpr int kMaxFalsifyBudget = 100000;
int falsify_budget(const CommandOptions& o);

// What the command line gave, for every subcommand; each study reads the fields it uses.
struct CommandOptions {
  std::string scenario;                 // the scenario file
  std::string json;                     // --json FILE, "-" for stdout
  std::string junit;                    // verify --junit FILE: JUnit XML (junit.hpp)
  std::string csv;                      // simulate --csv FILE
  std::optional<double> b_m;            // --b-m: stop-zone size instead of safety.b_m
  bool allow_unsafe = false;            // --allow-unsafe: run although (5.228) fails
  bool accept_coarse_dt = false;        // --accept-coarse-dt: run checks whose tolerance exceeds the bound
  bool allow_unchecked = false;         // verify --allow-unchecked: a claim no run checked does not make it exit 2
  CampaignOptions campaign;             // verify --runs, --threads, --shard, --out, --resume, --force
  std::optional<unsigned long long> seed;   // verify --seed; default: the scenario's campaign.seed
  std::optional<int> budget;            // tune --budget, >= 1; absent: the scenario's budgets; falsify --budget
  std::optional<long long> steps;       // reach --steps, >= 1; absent: the scenario's horizon
  double max_memory_bytes = 0;          // reach --max-memory; 0: a quarter of the machine's memory
  std::string algorithm = "esch";       // falsify --algorithm
  int threads = 2;                      // tune --threads, compare --threads
  std::string noise_reading = "stated"; // tune --noise-reading stated|alt
  bool progress = true;                 // not --quiet
  long long max_steps = kDefaultMaxSteps;   // --max-steps: sampling steps one simulated run may take
};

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
  using Command = std::function<int(const CommandOptions&)>;   // returns the exit code
  std::string kind;                     // the scenario files' `kind:`
  std::string title;                    // thesis section, one line
  std::vector<std::string> builtin_scenarios;   // file names in the scenario folder, in report order
  Command bounds, simulate, verify, tune, compare, falsify, reach;   // empty: not supported
  // Reads a scenario file and runs every check that comes before work (the work limit `max_steps`
  // included), as each subcommand does; throws core::InvalidParameter on any bad input. The fuzzer
  // calls it for every registered study.
  std::function<void(const std::string& path, long long max_steps)> validate;
  // The report's section for one scenario file: its JSON carries `kind` and `claims` (section_claims.hpp,
  // every claim the section states: the overview, JUnit and the report's exit code come from them);
  // raises `exit_code` only for what is not a claim (a failed hypothesis, the nominal run).
  std::function<nlohmann::json(const std::string& path, const ReportContext& ctx, int& exit_code)> report_section;
  // The section's body (after its heading) as document blocks, from its JSON alone.
  std::function<void(const nlohmann::json& section, Document& doc)> report_document;

  // The subcommands with a handler, in CLI order ("report" when it has a section).
  std::vector<std::string> subcommands() const;
  // The handler of a subcommand; throws core::InvalidParameter naming the ones it supports.
  const Command& command(const std::string& name) const;
};

}  // namespace smcv::analysis
