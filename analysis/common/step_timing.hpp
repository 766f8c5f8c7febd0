#pragma once
// `smcverify bench`: Google Benchmark on the steps a study builds from a scenario, with the scenario's
// own parameters (its controller step, its closed-loop step, its campaign's run-step): each step's CPU
// time per call, median and standard deviation over the repetitions, and the global operator new calls
// per call where the executable counts them (analysis/cli/count_allocations.hpp; Eigen's dynamic
// matrices call malloc and are not seen).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/study.hpp"

namespace smcv::analysis {

struct TimedStep {
  std::string name;            // "controller step"
  std::string what;            // what one call does, with its equations
  std::function<void()> call;  // one call; no exception may leave it
  double work = 1;             // steps one call takes (a campaign call runs many run-steps): times are per step
};

struct StepTiming {
  std::string name, what;
  double median_ns = 0, stddev_ns = 0;   // CPU time per step
  int repetitions = 0;
  double allocations = -1;               // operator new calls per step; -1: not counted by this executable
};

// Throws core::InvalidParameter for repetitions outside [1, 100] or min_time_s outside (0, 60].
std::vector<StepTiming> time_steps(const std::vector<TimedStep>& steps, int repetitions, double min_time_s);

// The command: the timings of `steps` printed (and with --json written) for `scenario` of `kind`.
int bench_command(const std::string& kind, const std::string& scenario, const std::vector<TimedStep>& steps, const BenchArgs& o);

}  // namespace smcv::analysis
