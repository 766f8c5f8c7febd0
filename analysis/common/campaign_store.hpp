#pragma once
// The campaign directory (verify --out DIR) and what it promises: it holds one campaign and loses
// none of its finished runs.
//
//   DIR/campaign.lock   held (flock) by the one process that writes DIR; it names that process
//   DIR/manifest.json   what the campaign is (campaign_runner.cpp's manifest_of), written atomically
//   DIR/runs.jsonl      one line per finished run, written as its batch ends and fdatasync'ed at
//                       least every 0.1 s (AppendFile); the
//                       final rewrite in index order is atomic (temporary file, sync, rename)
//   DIR/summary.json    the summary of the lines, written atomically by the command
//
// Every line read back is validated before it counts; a bad line is bad input naming file and line.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/output_files.hpp"

namespace smcv::analysis {

// A key a study adds to its run lines and reads back (the safety study's `collided`, ...).
struct LineKey {
  std::string name;
  nlohmann::json::value_t type;   // boolean, string, or number_float for any number
};

// The exclusive lock of `dir` for the rest of this process (released when it exits, also when it is
// killed). A second process gets InvalidParameter naming the holder recorded in the lock file.
void lock_campaign_dir(const std::filesystem::path& dir);

// Throws InvalidParameter naming `where` (file:line), the key, the value and the rule unless `line`
// is a run line of campaign `campaign_id` with `runs` runs: `index` an exact integer in [0, runs),
// `passed` and `assumptions_hold` booleans, `verdicts` an array of {property, outcome, unit, margin,
// tolerance, tolerance_bound, worst_ratio} with known outcomes consistent with the margin and the
// tolerance, `passed` = assumptions held and no verdict violated, and every `extra` key typed.
void validate_run_line(const nlohmann::json& line, const std::string& where, const std::string& campaign_id, int runs,
                       const std::vector<LineKey>& extra);

class CampaignStore {
 public:
  // Locks `dir` and makes it this campaign's. Without `resume` the directory must be new, empty or
  // hold only this suite's campaign files of a campaign that `force` discards (anything else is
  // refused unless `force`; a symlink at one of the campaign's names always is). With `resume` the
  // manifest must match `manifest` and the finished lines are read back and validated (a torn last
  // line is dropped, atomically); a directory holding neither manifest nor lines starts afresh.
  // Temporaries of a killed writer are removed.
  CampaignStore(const std::filesystem::path& dir, const nlohmann::json& manifest, int runs, bool resume, bool force,
                std::vector<LineKey> extra);

  // The lines read back by a resume, by index.
  std::map<int, nlohmann::json>& done() { return done_; }
  // Appends these finished lines (one batch) and syncs them.
  void append(const std::vector<nlohmann::json>& lines);
  // Rewrites runs.jsonl with the lines of `done` in index order, atomically.
  void finish(const std::map<int, nlohmann::json>& done);

 private:
  std::filesystem::path dir_;
  std::map<int, nlohmann::json> done_;
  std::unique_ptr<AppendFile> runs_;
};

// The names a campaign writes in its directory, for the collision checks of the CLI.
std::vector<std::filesystem::path> campaign_files(const std::filesystem::path& dir);

}  // namespace smcv::analysis
