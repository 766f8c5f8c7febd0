#include "analysis/common/campaign_runner.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/json_helpers.hpp"
#include "analysis/common/mpi_session.hpp"
#include "analysis/common/campaign_store.hpp"
#include "analysis/common/claims.hpp"
#include "analysis/common/parallel_errors.hpp"
#include "analysis/common/parallel_for.hpp"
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
  const nlohmann::json manifest = manifest_of(o, engine);
  require_threads(o.threads);   // before any work or file: libgomp aborts on a failed thread creation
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
  std::unique_ptr<CampaignStore> store;
  if (!o.out_dir.empty()) {
    store = std::make_unique<CampaignStore>(o.out_dir, manifest, o.runs, o.resume, o.force, o.line_keys);
    done = std::move(store->done());
  }
  std::vector<int> todo;
  for (int i = 0; i < o.runs; ++i)
    if (i % o.shard_count == o.shard_index && !done.count(i)) todo.push_back(i);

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
  auto keep = [&](std::vector<nlohmann::json> lines) {   // one finished batch: to the file at once, then in memory
    if (store) store->append(lines);
    for (auto& line : lines) {
      const int index = line["index"].get<int>();
      done[index] = std::move(line);
      ++finished;
    }
    progress.update(status);
  };
  if (mpi_size() > 1) {   // rank 0 of an MPI job: chunks to the workers, their lines to the file
    const int chunk = std::max<int>(lanes, static_cast<int>(todo.size()) / (8 * (mpi_size() - 1)));
    mpi_coordinate(todo, chunk, [&](const std::string& block) {
      std::istringstream in(block);
      std::vector<nlohmann::json> lines;
      for (std::string text; std::getline(in, text);)
        if (!text.empty()) lines.push_back(nlohmann::json::parse(text));
      keep(std::move(lines));
    });
  } else {
    const auto batches = batches_of(todo, batch_size(todo.size()));
    ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
    for (std::size_t k = 0; k < batches.size(); ++k) errors.run([&] {
      std::vector<nlohmann::json> lines = lines_of(batches[k]);
      std::lock_guard<std::mutex> lock(mutex);
      keep(std::move(lines));
    });
    errors.rethrow();
  }
  if (!todo.empty()) progress.done(status());
  if (store) store->finish(done);   // in index order, whatever the threads, ranks or resumes: one campaign, one file
  for (auto it = done.begin(); it != done.end();)   // another shard's line (merged file)
    it = it->first % o.shard_count != o.shard_index ? done.erase(it) : std::next(it);
  return done;
}

nlohmann::json summarize_campaign(const std::string& name, const std::map<int, nlohmann::json>& lines,
                                  const CampaignOptions& o) {
  nlohmann::json robust = nullptr;
  int passed = 0, bound_violations = 0, assumption_violations = 0;
  for (const auto& [index, j] : lines) {
    passed += j["passed"].get<bool>();
    const bool assumptions_hold = j["assumptions_hold"].get<bool>();
    assumption_violations += !assumptions_hold;
    bool violated = false;
    for (const auto& v : j.at("verdicts")) violated |= string_is(v.at("outcome"), "violated");
    nlohmann::json r = worst_robustness(j["verdicts"], assumptions_hold);
    if (!r.is_null() && (robust.is_null() || r["value"].get<double>() < robust["value"].get<double>())) {
      r["run"] = index;
      robust = r;
    }
    bound_violations += violated;
  }
  const auto claims = campaign_claims(lines);
  const int runs = static_cast<int>(lines.size());
  const int unchecked = not_checked(claims);
  return {{"scenario", name},
          {"runs", runs},
          {"runs_passed", passed},
          {"passed", runs > 0 && passed == runs && unchecked == 0},
          {"bound_violations", bound_violations},
          {"assumption_violations", assumption_violations},
          {"claims", claims_json(claims)},
          {"claims_not_checked", unchecked},
          {"worst_robustness", robust},
          {"seed", o.seed}};
}

}  // namespace smcv::analysis
