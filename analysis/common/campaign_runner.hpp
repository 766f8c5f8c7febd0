#pragma once
// The Monte-Carlo campaign machinery every study shares: options, the parallel runner that streams
// one JSON line per finished run to DIR/runs.jsonl (so an interrupted campaign keeps its runs and
// --resume continues it), shards (--shard K/N takes every N-th run), and the summary of the lines.
// A study supplies run_one(index), which draws run `index` from core::make_rng(seed, index), so
// results do not depend on threads or shards.
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/common/campaign_store.hpp"

namespace smcv::analysis {

// The version of runs.jsonl and manifest.json.
inline constexpr int kCampaignFormatVersion = 2;   // 2: a priori tolerances, unit-suffixed keys

// How a study that has both simulates its runs: lanes of its batched engine (the default) or one run
// at a time. The engine a campaign ran with is part of its identity (manifest.json).
enum class Engine { kBatched, kScalar };

struct CampaignOptions {
  int runs = 32;
  int threads = 1;
  unsigned long long seed = 1;
  int shard_index = 0;         // K - 1 of --shard K/N
  int shard_count = 1;
  std::string out_dir;         // empty: keep results in memory only
  bool resume = false;         // continue the campaign of out_dir (its manifest must match)
  bool force = false;          // start over although out_dir holds a campaign
  bool progress = true;        // runs done, rate, ETA on stderr
  nlohmann::json identity;     // what the study runs (kind, scenario content hash, overrides)
  Engine engine = Engine::kBatched;
  std::vector<LineKey> line_keys;   // keys the study adds to its lines and reads back (validated on resume)
};

// The identity of a scenario file for a campaign manifest: its kind and the hash of its bytes.
nlohmann::json scenario_identity(const std::string& kind, const std::string& path);

// Throws core::InvalidParameter for runs or threads < 1 and a shard outside 1 <= K <= N.
void check_campaign_options(const CampaignOptions& o);

// Runs this shard's runs not yet in DIR/runs.jsonl (in parallel, each appended as it finishes,
// progress on stderr) and returns every finished line of this shard by index. Each line has
// `index`, `passed`, `assumptions_hold` and `verdicts` [{property, outcome, margin, tolerance}], and
// `campaign`, the id of DIR/manifest.json. A directory that already holds runs is continued only with
// `resume` and a matching manifest (else core::InvalidParameter naming what differs), or cleared with
// `force`.
std::map<int, nlohmann::json> run_lines(const CampaignOptions& o,
                                        const std::function<nlohmann::json(int)>& run_one);

// The same for a batched engine: run_batch(indices) gives the lines of those runs in their order.
// Batches are `lanes` to 16 `lanes` runs (fewer when there are few runs per thread), handed to the
// threads or MPI ranks dynamically; a run's line must depend on its index alone. `engine` names the
// engine and its instruction set in the manifest (the per-run overload's is "scalar"), so that a
// campaign is resumed only by the engine that began it.
std::map<int, nlohmann::json> run_lines(const CampaignOptions& o,
                                        const std::function<std::vector<nlohmann::json>(const std::vector<int>&)>& run_batch,
                                        int lanes, const std::string& engine);

// The summary JSON: scenario, runs, runs_passed, passed (every run passed and every claim was
// checked), bound_violations, assumption_violations, claims (claims.hpp), claims_not_checked,
// worst_robustness, seed.
nlohmann::json summarize_campaign(const std::string& name, const std::map<int, nlohmann::json>& lines,
                                  const CampaignOptions& o);

}  // namespace smcv::analysis
