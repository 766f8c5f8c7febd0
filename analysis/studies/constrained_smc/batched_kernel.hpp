#pragma once
// The batched engine's kernel, one instantiation per instruction set (batched_kernel_avx2.cpp,
// batched_kernel_avx512bw.cpp, each compiled for its own ISA); batched_simulation.cpp picks one at run
// time with xsimd::dispatch, so the default build runs on any x86-64 machine (one without AVX2 runs
// the scalar engine: xsimd's SSE2 kernel measured 141 ns per run-step, slower than it).
#include <span>

#include <xsimd/xsimd.hpp>

#include "analysis/studies/constrained_smc/simulation.hpp"

namespace smcv::analysis {

struct BatchedKernel {
  // results[k] = simulate(s, bounds, setups[k]) (no trace), lanes of Arch's batch<double>.
  template <class Arch>
  void operator()(Arch, const Scenario& s, const ScenarioBounds& bounds, std::span<const RunSetup> setups,
                  std::span<RunResult> results) const;
};

#define SMCV_BATCHED_KERNEL(ARCH)                                                                    \
  template void BatchedKernel::operator()<ARCH>(ARCH, const Scenario&, const ScenarioBounds&,         \
                                                std::span<const RunSetup>, std::span<RunResult>) const
extern SMCV_BATCHED_KERNEL(xsimd::avx2);
extern SMCV_BATCHED_KERNEL(xsimd::avx512bw);

}  // namespace smcv::analysis
