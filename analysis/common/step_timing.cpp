#include "analysis/common/step_timing.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "core/errors.hpp"

// Defined by an executable that counts its allocations (analysis/cli/count_allocations.hpp); absent
// (a null address) otherwise.
extern "C" long long smcv_allocation_count() __attribute__((weak));

namespace smcv::analysis {

namespace {

// Collects the aggregates Google Benchmark computes over the repetitions.
class Collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const double ns = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) * 1e9;
      times[r.run_name.function_name][r.run_type == Run::RT_Aggregate ? r.aggregate_name : "run"] = ns;
    }
  }
  // [name][median | stddev | mean | cv | run (a single repetition's)] in ns
  std::map<std::string, std::map<std::string, double>> times;
};

// Over about 1000 steps of work (one call at least): a campaign call is many steps.
double allocations_per_call(const TimedStep& s) {
  if (!&smcv_allocation_count) return -1;
  s.call();   // warm: buffers sized on the first call are not the step's
  const int calls = std::max(1, static_cast<int>(1000 / s.work));
  const long long before = smcv_allocation_count();
  for (int i = 0; i < calls; ++i) s.call();
  return static_cast<double>(smcv_allocation_count() - before) / calls;
}

}  // namespace

std::vector<StepTiming> time_steps(const std::vector<TimedStep>& steps, int repetitions, double min_time_s) {
  if (repetitions < 1 || repetitions > 100)
    throw core::InvalidParameter("--repetitions", repetitions, "must be in [1, 100]", "the benchmark's repetitions");
  if (!(min_time_s > 0 && min_time_s <= 60))
    throw core::InvalidParameter("--min-time", min_time_s, "must be in (0, 60] s", "each repetition's least running time");
  std::vector<StepTiming> out;
  for (const auto& s : steps) {
    StepTiming t{s.name, s.what, 0, 0, repetitions, -1};
    t.allocations = allocations_per_call(s);
    if (t.allocations >= 0) t.allocations /= s.work;
    out.push_back(t);
  }
  int argc = 1;
  char name[] = "smcverify";
  char* argv[] = {name, nullptr};
  benchmark::Initialize(&argc, argv);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const TimedStep* s = &steps[i];
    benchmark::RegisterBenchmark(fmt::format("step{}", i).c_str(), [s](benchmark::State& st) {
      for (auto _ : st) s->call();
    })->Repetitions(repetitions)->ReportAggregatesOnly(true)->MinTime(min_time_s)->Unit(benchmark::kNanosecond);
  }
  Collector c;
  benchmark::RunSpecifiedBenchmarks(&c);
  benchmark::ClearRegisteredBenchmarks();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto& m = c.times[fmt::format("step{}", i)];
    const auto at = m.find(repetitions == 1 ? "run" : "median");
    if (at == m.end()) throw std::logic_error(fmt::format("bench: Google Benchmark reported no time for {}", steps[i].name));
    out[i].median_ns = at->second / steps[i].work;
    out[i].stddev_ns = repetitions == 1 ? 0.0 : m.at("stddev") / steps[i].work;
  }
  return out;
}

int bench_command(const std::string& kind, const std::string& scenario, const std::vector<TimedStep>& steps, const BenchArgs& o) {
  const auto t = time_steps(steps, o.repetitions, o.min_time_s);
  nlohmann::json j = {{"kind", kind}, {"scenario", scenario}, {"repetitions", o.repetitions}, {"min_time_s", o.min_time_s},
                      {"time", "CPU time per step, median and standard deviation over the repetitions (Google Benchmark)"},
                      {"steps", nlohmann::json::array()}};
  for (const auto& s : t)
    j["steps"].push_back({{"name", s.name}, {"what", s.what}, {"median_ns", s.median_ns}, {"stddev_ns", s.stddev_ns},
                          {"allocations_per_step", s.allocations >= 0 ? nlohmann::json(s.allocations) : nlohmann::json(nullptr)}});
  if (!o.json.empty()) write_json(j, o.json);
  if (o.json != "-") {
    std::cout << fmt::format("{}: CPU time per step, median (standard deviation) of {} repetitions\n", scenario, o.repetitions);
    for (const auto& s : t)
      std::cout << fmt::format("  {:<22} {:>10.4g} ns ({:.2g} ns)  {}  {}\n", s.name, s.median_ns, s.stddev_ns,
                               s.allocations >= 0 ? fmt::format("{:g} allocations", s.allocations) : "allocations not counted",
                               s.what);
  }
  return 0;
}

}  // namespace smcv::analysis
