#include "analysis/studies/hrc_safety/safety_batched.hpp"

#include "analysis/studies/constrained_smc/batched_dispatch.hpp"
#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/hrc_safety/safety_kernel.hpp"

namespace smcv::analysis {

std::vector<SafetyRunResult> simulate_safety_batch(const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                                                   std::span<const SafetyRunSetup> setups, const std::string& isa) {
  require_batch_support(s.task);
  std::vector<SafetyRunResult> results(setups.size());
  run_batch_kernel(isa, SafetyKernel{}, s, bounds, setups, std::span<SafetyRunResult>(results));
  return results;
}

}  // namespace smcv::analysis
