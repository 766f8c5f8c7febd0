#include "analysis/studies/hrc_safety/safety_batched.hpp"

#include <fmt/format.h>

#include "analysis/studies/constrained_smc/batched_dispatch.hpp"
#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/hrc_safety/safety_kernel.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

bool safety_batch_supports(const SafetyScenario& s) { return !s.rk4 && !available_batch_isas().empty(); }

std::vector<SafetyRunResult> simulate_safety_batch(const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                                                   std::span<const SafetyRunSetup> setups, const std::string& isa) {
  if (s.rk4)
    throw core::InvalidParameter(fmt::format("--engine batched: {} integrates with rk4; the batched engine runs the "
                                             "Euler step only (--engine scalar runs it)", s.name));
  std::vector<SafetyRunResult> results(setups.size());
  run_batch_kernel(isa, SafetyKernel{}, s, bounds, setups, std::span<SafetyRunResult>(results));
  return results;
}

}  // namespace smcv::analysis
