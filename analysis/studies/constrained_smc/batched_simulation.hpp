#pragma once
// The batched engine of a robot campaign: runs advanced together in SIMD lanes
// (structure of arrays, 4 or 8 runs per vector by the instruction set found at run time), the
// controller (5.161)-(5.165), the computed torque (5.152) and the dynamics (5.147) evaluated with
// xsimd's vectorized sin, cos and pow; each lane keeps its own waypoint switching, payload pickup
// and monitors with masks, and a lane whose run ends takes the next run. It gives simulate()'s
// RunResult (without trace) through the same initial_box_violation() and finish_run().
#include <map>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/common/campaign_runner.hpp"

#include "analysis/studies/constrained_smc/simulation.hpp"

namespace smcv::analysis {

// Whether the batched engine runs this scenario here: the Euler step (the thesis' integrator) on a
// machine with AVX2 at least; RK4 scenarios run scalar. Setups with a disturbance (falsify) are not
// campaign runs and run scalar too.
bool batch_supports(const Scenario& s);   // a SafetyScenario passes its task
// Throws core::InvalidParameter naming why the batched engine does not run `s` (rk4, no AVX2).
void require_batch_support(const Scenario& s);

// A kernel: "avx512bw" (8 lanes) or "avx2" (4).
struct BatchIsa {
  const char* name;
  int lanes;
};
// The best kernel this machine runs (cpuid); {"none", 0} without AVX2.
BatchIsa batch_isa();
// Every kernel this machine runs, best first.
std::vector<BatchIsa> available_batch_isas();

// simulate(s, bounds, setup) of every setup, without trace, with the kernel `isa` names (empty: the
// best). Throws core::InvalidParameter if !batch_supports(s), a setup has a disturbance, or `isa`
// is not one this machine runs. A run's result depends on its setup alone (not on its lane, its
// neighbours or how the setups are split).
std::vector<RunResult> simulate_batch(const Scenario& s, const ScenarioBounds& bounds,
                                      std::span<const RunSetup> setups, const std::string& isa = "");

// A campaign's lines (campaign_runner's run_lines) with the engine o.engine asks for, the batched one
// only where `batched_here` (else one run at a time): draw(index) gives a run's setup, one(setup) its
// result, batch(setups) theirs, line(index, setup, result) its JSON line. `engine` gets the engine's
// name as the manifest records it ("scalar", "batched (avx512bw)").
template <class Draw, class One, class Batch, class Line>
std::map<int, nlohmann::json> engine_lines(const CampaignOptions& o, bool batched_here, Draw draw, One one, Batch batch,
                                           Line line, std::string& engine) {
  if (o.engine == Engine::kScalar || !batched_here) {
    engine = "scalar";
    return run_lines(o, [&](int index) {
      const auto setup = draw(index);
      return line(index, setup, one(setup));
    });
  }
  const BatchIsa isa = batch_isa();
  engine = fmt::format("batched ({})", isa.name);
  return run_lines(
      o,
      [&](const std::vector<int>& indices) {
        std::vector<decltype(draw(0))> setups;
        for (int index : indices) setups.push_back(draw(index));
        const auto results = batch(std::span<const decltype(draw(0))>(setups));
        std::vector<nlohmann::json> out;
        for (std::size_t k = 0; k < indices.size(); ++k) out.push_back(line(indices[k], setups[k], results[k]));
        return out;
      },
      isa.lanes, engine);
}

}  // namespace smcv::analysis
