#include "analysis/common/campaign_runner.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>

#include <fmt/format.h>

#include "analysis/common/parallel_errors.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;

void check_campaign_options(const CampaignOptions& o) {
  if (o.runs < 1) throw core::InvalidParameter("--runs", o.runs, "must be >= 1", "campaign");
  if (o.threads < 1) throw core::InvalidParameter("--threads", o.threads, "must be >= 1", "campaign");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw core::InvalidParameter(fmt::format("--shard {}/{}: need 1 <= K <= N", o.shard_index + 1, o.shard_count));
}


std::map<int, nlohmann::json> run_lines(const CampaignOptions& o,
                                        const std::function<nlohmann::json(int)>& run_one) {
  std::map<int, nlohmann::json> done;
  fs::path file;
  if (!o.out_dir.empty()) {
    fs::create_directories(o.out_dir);
    file = fs::path(o.out_dir) / "runs.jsonl";
    if (o.resume && fs::exists(file)) {
      std::ifstream in(file);
      for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        try {
          const auto j = nlohmann::json::parse(line);
          done[j.at("index").get<int>()] = j;
        } catch (const std::exception&) {   // a line cut by an interruption: run it again
        }
      }
    } else if (fs::exists(file)) {
      fs::remove(file);
    }
  }
  std::vector<int> todo;
  for (int i = 0; i < o.runs; ++i)
    if (i % o.shard_count == o.shard_index && !done.count(i)) todo.push_back(i);

  std::ofstream sink;
  if (!file.empty()) sink.open(file, std::ios::app);
  std::mutex mutex;
  int finished = 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
  for (std::size_t k = 0; k < todo.size(); ++k) errors.run([&] {
    const int index = todo[k];
    nlohmann::json line = run_one(index);
    std::lock_guard<std::mutex> lock(mutex);
    if (sink.is_open()) sink << line.dump() << '\n' << std::flush;
    done[index] = std::move(line);
    ++finished;
    const auto now = std::chrono::steady_clock::now();
    if (o.progress && (now - last_print > std::chrono::seconds(1) || finished == (int)todo.size())) {
      last_print = now;
      const double secs = std::chrono::duration<double>(now - start).count();
      const double rate = finished / std::max(secs, 1e-9);
      std::cerr << fmt::format("\rverify: {}/{} runs, {:.1f} runs/s, ETA {:.0f} s", finished,
                               todo.size(), rate, (todo.size() - finished) / rate)
                << (finished == (int)todo.size() ? "\n" : "") << std::flush;
    }
  });
  errors.rethrow();
  for (auto it = done.begin(); it != done.end();)   // another shard's line (merged file)
    it = it->first % o.shard_count != o.shard_index ? done.erase(it) : std::next(it);
  return done;
}

nlohmann::json summarize_campaign(const std::string& name, const std::map<int, nlohmann::json>& lines,
                         const CampaignOptions& o) {
  nlohmann::json worst = nlohmann::json::object();
  int passed = 0, bound_violations = 0, assumption_violations = 0;
  for (const auto& [index, j] : lines) {
    passed += j["passed"].get<bool>();
    assumption_violations += !j["assumptions_hold"].get<bool>();
    bool violated = false;
    for (const auto& v : j["verdicts"]) {
      const auto outcome = v["outcome"].get<std::string>();
      violated |= outcome == "violated";
      if (outcome == "not applicable") continue;
      const std::string key = v["property"];
      const double m = v["margin"];
      if (!worst.contains(key) || m < worst[key]["margin"].get<double>())
        worst[key] = {{"margin", m}, {"tolerance", v["tolerance"]}, {"run", index}};
    }
    bound_violations += violated;
  }
  return {{"scenario", name},
          {"runs", static_cast<int>(lines.size())},
          {"passed", passed},
          {"bound_violations", bound_violations},
          {"assumption_violations", assumption_violations},
          {"worst", worst},
          {"seed", o.seed}};
}

}  // namespace smcv::analysis
