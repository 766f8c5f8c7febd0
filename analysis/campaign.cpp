#include "analysis/campaign.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;

RunSetup draw_run(const Scenario& c, unsigned long long seed, int index) {
  core::Rng rng = core::make_rng(seed, static_cast<std::uint64_t>(index));
  RunSetup r;
  r.truth = c.robot;
  r.payload_kg = core::uniform(rng, c.payload_range[0], std::nextafter(c.payload_range[1], 1e300));
  r.truth.fv = core::uniform(rng, c.fv_range[0], std::nextafter(c.fv_range[1], 1e300));
  r.truth.fs = core::uniform(rng, c.fs_range[0], std::nextafter(c.fs_range[1], 1e300));
  for (int j = 0; j < 2; ++j) {
    r.q0(j) = c.waypoints[0].q(j) + core::uniform(rng, -1, 1) * c.q_halfwidth(j);
    r.qd0(j) = core::uniform(rng, -1, 1) * c.qdot_halfwidth(j);
  }
  return r;
}

namespace {

nlohmann::json run_line(int index, const RunSetup& setup, const RunResult& r) {
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : r.verdicts)
    v.push_back({{"property", x.property}, {"outcome", core::to_string(x.outcome)},
                 {"margin", x.margin}, {"tolerance", x.tolerance}});
  nlohmann::json reached = nlohmann::json::array();
  for (const auto& s : r.segments) reached.push_back(s.reached_at_s - s.start_s);
  return {{"index", index},
          {"passed", r.passed()},
          {"assumptions_hold", r.assumptions_hold},
          {"payload_kg", setup.payload_kg},
          {"fv", setup.truth.fv},
          {"fs", setup.truth.fs},
          {"q0_rad", {setup.q0(0), setup.q0(1)}},
          {"max_abs_psi", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"worst_constraint_margin_rad_s", r.worst_constraint_margin},
          {"reached_after_s", reached},
          {"verdicts", v}};
}

}  // namespace

nlohmann::json run_campaign(const Scenario& s, const CampaignOptions& o) {
  if (o.runs < 1) throw core::InvalidParameter("--runs", o.runs, "must be >= 1", "campaign");
  if (o.threads < 1) throw core::InvalidParameter("--threads", o.threads, "must be >= 1", "campaign");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw core::InvalidParameter(fmt::format("--shard {}/{}: need 1 <= K <= N", o.shard_index + 1, o.shard_count));
  const Scenario c = campaign_view(s);
  const ScenarioBounds bounds = compute_bounds(c);
  core::require_all(bounds.hypotheses);
  return run_campaign(c, bounds, o);
}

nlohmann::json run_campaign(const Scenario& c, const ScenarioBounds& bounds, const CampaignOptions& o) {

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
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const int index = todo[k];
    const RunSetup setup = draw_run(c, o.seed, index);
    const RunResult r = simulate(c, bounds, setup);
    nlohmann::json line = run_line(index, setup, r);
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
  }

  nlohmann::json worst = nlohmann::json::object();
  int passed = 0, bound_violations = 0, assumption_violations = 0;
  int counted = 0;
  for (const auto& [index, j] : done) {
    if (index % o.shard_count != o.shard_index) continue;   // another shard's line (merged file)
    ++counted;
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
  return {{"scenario", c.name},
          {"runs", counted},
          {"passed", passed},
          {"bound_violations", bound_violations},
          {"assumption_violations", assumption_violations},
          {"worst", worst},
          {"seed", o.seed}};
}

}  // namespace smcv::analysis
