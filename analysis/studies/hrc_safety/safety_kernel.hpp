#pragma once
// The safety engine's kernel, one instantiation per instruction set (safety_kernel_avx2.cpp,
// safety_kernel_avx512bw.cpp); safety_batched.cpp picks one at run time (batched_dispatch.hpp).
#include <span>

#include <xsimd/xsimd.hpp>

#include "analysis/studies/hrc_safety/simulation.hpp"

namespace smcv::analysis {

struct SafetyKernel {
  // results[k] = simulate_safety(s, bounds, setups[k]) (no trace), lanes of Arch's batch<double>.
  template <class Arch>
  void operator()(Arch, const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                  std::span<const SafetyRunSetup> setups, std::span<SafetyRunResult> results) const;
};

#define SMCV_SAFETY_KERNEL(ARCH)                                                                       \
  template void SafetyKernel::operator()<ARCH>(ARCH, const SafetyScenario&, const SafetyScenarioBounds&,  \
                                               std::span<const SafetyRunSetup>, std::span<SafetyRunResult>) const
extern SMCV_SAFETY_KERNEL(xsimd::avx2);
extern SMCV_SAFETY_KERNEL(xsimd::avx512bw);

}  // namespace smcv::analysis
