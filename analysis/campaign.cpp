#include "analysis/campaign.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <functional>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "analysis/json_output.hpp"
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


namespace {

void check_options(const CampaignOptions& o) {
  if (o.runs < 1) throw core::InvalidParameter("--runs", o.runs, "must be >= 1", "campaign");
  if (o.threads < 1) throw core::InvalidParameter("--threads", o.threads, "must be >= 1", "campaign");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw core::InvalidParameter(fmt::format("--shard {}/{}: need 1 <= K <= N", o.shard_index + 1, o.shard_count));
}

// Runs this shard's runs not yet in DIR/runs.jsonl (in parallel, each appended as it finishes,
// progress on stderr) and returns every finished line of this shard by index.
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
#pragma omp parallel for schedule(dynamic) num_threads(o.threads)
  for (std::size_t k = 0; k < todo.size(); ++k) {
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
  }
  for (auto it = done.begin(); it != done.end();)   // another shard's line (merged file)
    it = it->first % o.shard_count != o.shard_index ? done.erase(it) : std::next(it);
  return done;
}

nlohmann::json summarize(const std::string& name, const std::map<int, nlohmann::json>& lines,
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

}  // namespace

nlohmann::json run_campaign(const Scenario& s, const CampaignOptions& o) {
  check_options(o);
  const Scenario c = campaign_view(s);
  const ScenarioBounds bounds = compute_bounds(c);
  core::require_all(bounds.hypotheses);
  return run_campaign(c, bounds, o);
}

nlohmann::json run_campaign(const Scenario& c, const ScenarioBounds& bounds, const CampaignOptions& o) {
  check_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const RunSetup setup = draw_run(c, o.seed, index);
    return run_line(index, setup, simulate(c, bounds, setup));
  });
  return summarize(c.name, lines, o);
}

SafetyRunSetup draw_safety_run(const Scenario& c, unsigned long long seed, int index) {
  const RunSetup base = draw_run(c, seed, index);
  const auto& kinds = c.safety->campaign_paths;
  core::Rng rng = core::make_rng(core::mix_seed(seed, 0x5afe), static_cast<std::uint64_t>(index));
  const auto links = controllers::robot_links(c.robot.d1, c.robot.d2, base.q0);
  return {base.truth, base.payload_kg, base.q0, base.qd0,
          random_plan(*c.safety, kinds[static_cast<std::size_t>(index) % kinds.size()], links, rng)};
}

nlohmann::json run_safety_campaign(const Scenario& c, const SafetyScenarioBounds& bounds,
                                   const CampaignOptions& o) {
  check_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const SafetyRunSetup setup = draw_safety_run(c, o.seed, index);
    const SafetyRunResult r = simulate_safety(c, bounds, setup);
    nlohmann::json line = safety_run_json(r);
    line["index"] = index;
    line["obstacle"] = setup.obstacle.kind;
    line["payload_kg"] = setup.payload_kg;
    line["fv"] = setup.truth.fv;
    line["fs"] = setup.truth.fs;
    line.erase("stop_zone_events");
    return line;
  });
  nlohmann::json summary = summarize(c.name, lines, o);
  int collisions = 0, above = 0;
  double worst_speed = 0;
  nlohmann::json by_kind = nlohmann::json::object();
  const double bound = bounds.theorem.v_collision.hi;
  for (const auto& [index, j] : lines) {
    const std::string kind = j["obstacle"];
    const bool hit = j["collided"].get<bool>();
    const double v = j["worst_collision_speed_m_s"];
    collisions += hit;
    above += hit && v > bound;
    worst_speed = std::max(worst_speed, v);
    auto& k = by_kind[kind];
    if (k.is_null()) k = {{"runs", 0}, {"passed", 0}, {"collisions", 0}, {"worst_collision_speed_m_s", 0.0}};
    k["runs"] = k["runs"].get<int>() + 1;
    k["passed"] = k["passed"].get<int>() + j["passed"].get<bool>();
    k["collisions"] = k["collisions"].get<int>() + hit;
    k["worst_collision_speed_m_s"] = std::max(k["worst_collision_speed_m_s"].get<double>(), v);
  }
  summary["collisions"] = collisions;
  summary["collisions_above_bound"] = above;
  summary["worst_collision_speed_m_s"] = worst_speed;
  summary["v_collision_bound_m_s"] = bound;
  summary["b_m"] = c.safety->b;
  summary["b_sufficient"] = bounds.theorem.b_sufficient;
  summary["by_obstacle"] = by_kind;
  return summary;
}

}  // namespace smcv::analysis
