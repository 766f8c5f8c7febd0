#include "analysis/studies/constrained_smc/batched_simulation.hpp"

#include <fmt/format.h>

#include "analysis/studies/constrained_smc/batched_dispatch.hpp"
#include "analysis/studies/constrained_smc/batched_kernel.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

bool batch_supports(const Scenario& s) { return s.integration == Integration::kEuler && !available_batch_isas().empty(); }

std::vector<BatchIsa> available_batch_isas() {
  // xsimd::dispatch's rule: a kernel runs if this machine's best instruction set (cpuid) reaches its version.
  const unsigned best = xsimd::available_architectures().best;
  std::vector<BatchIsa> out;
  BatchKernels::for_each([&](auto arch) {
    using Arch = decltype(arch);
    if (Arch::version() <= best) out.push_back({Arch::name(), static_cast<int>(Arch::alignment() / sizeof(double))});
  });
  return out;
}

void require_batch_support(const Scenario& s) {
  if (s.integration != Integration::kEuler)
    throw core::InvalidParameter(fmt::format("--engine batched: {} integrates with rk4; the batched engine runs the "
                                             "Euler step only (--engine scalar runs it)", s.name));
  if (available_batch_isas().empty())
    throw core::InvalidParameter("--engine batched: this machine has no AVX2 (--engine scalar runs it)");
}

BatchIsa batch_isa() {
  const auto isas = available_batch_isas();
  return isas.empty() ? BatchIsa{"none", 0} : isas.front();
}

std::vector<RunResult> simulate_batch(const Scenario& s, const ScenarioBounds& bounds,
                                      std::span<const RunSetup> setups, const std::string& isa) {
  require_batch_support(s);
  for (const RunSetup& u : setups)
    if (!u.disturbance.empty())
      throw core::InvalidParameter("--engine batched: a run with a disturbance is not a campaign draw (--engine scalar)");
  std::vector<RunResult> results(setups.size());
  run_batch_kernel(isa, BatchedKernel{}, s, bounds, setups, std::span<RunResult>(results));
  return results;
}

}  // namespace smcv::analysis
