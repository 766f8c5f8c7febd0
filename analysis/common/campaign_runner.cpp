#include "analysis/common/campaign_runner.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <cstdint>
#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/json_helpers.hpp"
#include "analysis/common/mpi_session.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/parallel_errors.hpp"
#include "analysis/common/progress.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;

nlohmann::json scenario_identity(const std::string& kind, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return {{"kind", kind}, {"scenario_fnv1a64", fnv1a64(bytes.str())}};
}

void check_campaign_options(const CampaignOptions& o) {
  if (o.runs < 1) throw core::InvalidParameter("--runs", o.runs, "must be >= 1", "campaign");
  if (o.threads < 1) throw core::InvalidParameter("--threads", o.threads, "must be >= 1", "campaign");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw core::InvalidParameter(fmt::format("--shard {}/{}: need 1 <= K <= N", o.shard_index + 1, o.shard_count));
}


namespace {

// What a campaign directory is for: the study's identity (kind, scenario content, overrides) plus
// seed, run count, shard and the formats. `id` hashes everything but the shard, so that the lines of
// the shards of one campaign can be merged.
nlohmann::json manifest_of(const CampaignOptions& o, const std::string& engine) {
  nlohmann::json m = {{"study", o.identity}, {"seed", o.seed}, {"runs", o.runs},
                      {"engine", engine},
                      {"format_version", kCampaignFormatVersion}, {"suite_version", SMCV_VERSION}};
  m["id"] = fnv1a64(m.dump());
  m["shard"] = fmt::format("{}/{}", o.shard_index + 1, o.shard_count);
  return m;
}

// Refuses a directory written for another campaign, naming every field that differs. A merge (the
// lines of all shards, resumed as 1/1) may differ in the shard only.
void check_manifest(const fs::path& file, const nlohmann::json& ours) {
  if (!fs::exists(file))
    throw core::InvalidParameter(fmt::format("{}: missing: the runs beside it cannot be tied to this campaign "
                                             "(start over with --force)", file.string()));
  nlohmann::json theirs;
  try {
    std::ifstream in(file);
    theirs = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw core::InvalidParameter(fmt::format("{}: not a campaign manifest: {}", file.string(), e.what()));
  }
  std::vector<std::string> diffs;
  for (const char* key : {"study", "seed", "runs", "format_version", "suite_version"})
    if (!theirs.contains(key) || theirs[key] != ours[key])
      diffs.push_back(fmt::format("{}: {} here, {} in the directory", key, ours[key].dump(),
                                  theirs.contains(key) ? theirs[key].dump() : "nothing"));
  if (theirs.value("shard", "") != ours["shard"].get<std::string>() && ours["shard"] != "1/1")
    diffs.push_back(fmt::format("shard: {} here, {} in the directory", ours["shard"].dump(),
                                theirs.value("shard", std::string("nothing"))));
  if (!diffs.empty())
    throw core::InvalidParameter(fmt::format("--resume: {} belongs to another campaign ({})", file.string(),
                                             fmt::join(diffs, "; ")));
}

// The finished lines of DIR/runs.jsonl. A torn last line (an interrupted write) is dropped and its run
// done again; any other unreadable line, a line of another campaign or an index outside the campaign
// is refused.
std::map<int, nlohmann::json> read_lines(const fs::path& file, const nlohmann::json& manifest, int runs) {
  std::vector<std::string> text;
  {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) text.push_back(line);
  }
  std::map<int, nlohmann::json> done;
  for (std::size_t n = 0; n < text.size(); ++n) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text[n]);
    } catch (const std::exception&) {
      if (n + 1 == text.size()) break;   // torn last line
      throw core::InvalidParameter(fmt::format("{}:{}: not a JSON line", file.string(), n + 1));
    }
    if (!j.is_object() || !j.contains("index") || !j["index"].is_number_integer() || j.value("campaign", "") != manifest["id"])
      throw core::InvalidParameter(fmt::format("{}:{}: a line of another campaign (campaign {}, this one {})",
                                               file.string(), n + 1, j.is_object() ? j.value("campaign", "none") : "none",
                                               manifest["id"].get<std::string>()));
    const int index = j["index"].get<int>();
    if (index < 0 || index >= runs)
      throw core::InvalidParameter(fmt::format("{}:{}: run index {} outside [0, {})", file.string(), n + 1, index, runs));
    done[index] = std::move(j);
  }
  return done;
}

}  // namespace

std::map<int, nlohmann::json> run_lines(const CampaignOptions& o,
                                        const std::function<nlohmann::json(int)>& run_one) {
  return run_lines(
      o,
      [&](const std::vector<int>& indices) {
        std::vector<nlohmann::json> lines;
        for (int index : indices) lines.push_back(run_one(index));
        return lines;
      },
      1, "scalar");
}

namespace {
// Consecutive pieces of `indices` of at most `size` runs each.
std::vector<std::vector<int>> batches_of(const std::vector<int>& indices, std::size_t size) {
  std::vector<std::vector<int>> out;
  for (std::size_t k = 0; k < indices.size(); k += size)
    out.emplace_back(indices.begin() + static_cast<long>(k),
                     indices.begin() + static_cast<long>(std::min(indices.size(), k + size)));
  return out;
}
}  // namespace

std::map<int, nlohmann::json> run_lines(const CampaignOptions& o,
                                        const std::function<std::vector<nlohmann::json>(const std::vector<int>&)>& run_batch,
                                        int lanes, const std::string& engine) {
  std::map<int, nlohmann::json> done;
  fs::path file;
  const nlohmann::json manifest = manifest_of(o, engine);
  auto lines_of = [&](const std::vector<int>& indices) {   // the runs' lines, tied to this campaign
    std::vector<nlohmann::json> lines = run_batch(indices);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      lines[k]["index"] = indices[k];
      lines[k]["campaign"] = manifest["id"];
    }
    return lines;
  };
  auto batch_size = [&](std::size_t runs) {   // lanes .. 16 lanes, about 4 batches per thread
    if (lanes <= 1) return std::size_t{1};
    const auto per_thread = runs / (4 * static_cast<std::size_t>(o.threads));
    return std::clamp(per_thread, static_cast<std::size_t>(lanes), 16 * static_cast<std::size_t>(lanes));
  };
  if (mpi_size() > 1 && mpi_rank() != 0) {   // an MPI worker: rank 0 owns the directory and the outputs
    mpi_work([&](const std::vector<int>& indices) {
      const auto batches = batches_of(indices, batch_size(indices.size()));
      std::vector<std::string> lines(batches.size());
      ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
      for (std::size_t k = 0; k < batches.size(); ++k) errors.run([&] {
        std::vector<std::string> text;
        for (const auto& line : lines_of(batches[k])) text.push_back(line.dump());
        lines[k] = fmt::format("{}", fmt::join(text, "\n"));
      });
      errors.rethrow();
      return fmt::format("{}", fmt::join(lines, "\n"));
    });
    throw MpiWorkerFinished{};
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir, "--out");
    file = fs::path(o.out_dir) / "runs.jsonl";
    const fs::path manifest_file = fs::path(o.out_dir) / "manifest.json";
    if (fs::exists(file)) {
      if (o.resume) {
        check_manifest(manifest_file, manifest);
        done = read_lines(file, manifest, o.runs);
        std::ofstream rewrite = open_output(file, "--out");   // without the torn line, before appending
        for (const auto& [index, j] : done) rewrite << j.dump() << '\n';
        finish_output(rewrite, file, "--out");
      } else if (o.force) {
        fs::remove(file);
      } else {
        throw core::InvalidParameter(fmt::format("{}: a campaign is already there: --resume continues it, "
                                                 "--force starts over", file.string()));
      }
    }
    write_text(manifest_file, manifest.dump(2) + "\n", "--out");
  }
  std::vector<int> todo;
  for (int i = 0; i < o.runs; ++i)
    if (i % o.shard_count == o.shard_index && !done.count(i)) todo.push_back(i);

  std::ofstream sink;
  if (!file.empty()) sink = open_output(file, "--out", std::ios::out | std::ios::app);
  std::mutex mutex;
  int finished = 0;
  const auto start = std::chrono::steady_clock::now();
  Progress progress(o.progress);
  auto status = [&] {
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = finished / std::max(secs, 1e-9);
    return fmt::format("verify: {}/{} runs, {:.1f} runs/s, ETA {:.0f} s", finished, todo.size(), rate,
                       (todo.size() - finished) / std::max(rate, 1e-9));
  };
  auto keep = [&](nlohmann::json line) {   // one finished run: to the file at once, then in memory
    const int index = line["index"].get<int>();
    if (sink.is_open()) sink << line.dump() << '\n' << std::flush;
    done[index] = std::move(line);
    ++finished;
    progress.update(status);
  };
  if (mpi_size() > 1) {   // rank 0 of an MPI job: chunks to the workers, their lines to the file
    const int chunk = std::max<int>(lanes, static_cast<int>(todo.size()) / (8 * (mpi_size() - 1)));
    mpi_coordinate(todo, chunk, [&](const std::string& block) {
      std::istringstream in(block);
      for (std::string text; std::getline(in, text);)
        if (!text.empty()) keep(nlohmann::json::parse(text));
    });
  } else {
    const auto batches = batches_of(todo, batch_size(todo.size()));
    ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
    for (std::size_t k = 0; k < batches.size(); ++k) errors.run([&] {
      std::vector<nlohmann::json> lines = lines_of(batches[k]);
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& line : lines) keep(std::move(line));
    });
    errors.rethrow();
  }
  if (!todo.empty()) progress.done(status());
  if (sink.is_open()) {
    finish_output(sink, file, "--out");
    // In index order, whatever the threads, ranks or resumes: one campaign, one file.
    std::ofstream sorted = open_output(file, "--out");
    for (const auto& [index, j] : done) sorted << j.dump() << '\n';
    finish_output(sorted, file, "--out");
  }
  for (auto it = done.begin(); it != done.end();)   // another shard's line (merged file)
    it = it->first % o.shard_count != o.shard_index ? done.erase(it) : std::next(it);
  return done;
}

nlohmann::json summarize_campaign(const std::string& name, const std::map<int, nlohmann::json>& lines,
                         const CampaignOptions& o) {
  nlohmann::json worst = nlohmann::json::object();
  nlohmann::json robust = nullptr;
  int passed = 0, bound_violations = 0, assumption_violations = 0;
  for (const auto& [index, j] : lines) {
    passed += j["passed"].get<bool>();
    const bool assumptions_hold = j["assumptions_hold"].get<bool>();
    assumption_violations += !assumptions_hold;
    bool violated = false;
    for (const auto& v : j["verdicts"]) {
      const auto outcome = v["outcome"].get<std::string>();
      violated |= outcome == "violated";
      if (outcome == "not applicable") continue;
      const std::string key = v["property"];
      const double m = v["margin"];
      if (!worst.contains(key) || m < worst[key]["margin"].get<double>()) {
        const nlohmann::json ratio = worst.contains(key) ? worst[key]["worst_ratio"] : nlohmann::json(nullptr);
        worst[key] = {{"margin", m}, {"unit", v["unit"]}, {"tolerance", v["tolerance"]}, {"run", index}, {"worst_ratio", ratio},
                      {"bound", v.contains("tolerance_bound") ? v["tolerance_bound"] : nlohmann::json(nullptr)}};
      }
      const nlohmann::json& r = v.contains("worst_ratio") ? v["worst_ratio"] : nlohmann::json(nullptr);
      nlohmann::json& kept = worst[key]["worst_ratio"];
      if (r.is_number() && (kept.is_null() || r.get<double>() > kept.get<double>())) kept = r;
    }
    nlohmann::json r = worst_robustness(j["verdicts"], assumptions_hold);
    if (!r.is_null() && (robust.is_null() || r["value"].get<double>() < robust["value"].get<double>())) {
      r["run"] = index;
      robust = r;
    }
    bound_violations += violated;
  }
  const int runs = static_cast<int>(lines.size());
  return {{"scenario", name},
          {"runs", runs},
          {"runs_passed", passed},
          {"passed", runs > 0 && passed == runs},
          {"bound_violations", bound_violations},
          {"assumption_violations", assumption_violations},
          {"worst", worst},
          {"worst_robustness", robust},
          {"seed", o.seed}};
}

}  // namespace smcv::analysis
