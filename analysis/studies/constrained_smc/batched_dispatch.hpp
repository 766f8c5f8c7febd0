#pragma once
// The batched engines' kernels by instruction set (robot: batched_simulation.cpp, safety:
// hrc_safety/safety_batched.cpp): xsimd::dispatch picks the best this machine runs (cpuid), or a
// named one. Included by the dispatching translation units only (compiled for the baseline ISA).
#include <string>

#include <fmt/format.h>
#include <xsimd/xsimd.hpp>

#include "core/errors.hpp"

namespace smcv::analysis {

using BatchKernels = xsimd::arch_list<xsimd::avx512bw, xsimd::avx2>;   // the dispatcher's order, best first

// kernel(Arch{}, args...) for the best available kernel (`isa` empty) or the one `isa` names; throws
// core::InvalidParameter if this machine runs none of them or not the one named.
template <class Kernel, class... Args>
void run_batch_kernel(const std::string& isa, const Kernel& kernel, Args&&... args) {
  const unsigned best = xsimd::available_architectures().best;
  bool ran = false;
  BatchKernels::for_each([&](auto arch) {
    using Arch = decltype(arch);
    if (!ran && (isa.empty() || isa == Arch::name()) && Arch::version() <= best) {
      kernel(arch, args...);
      ran = true;
    }
  });
  if (!ran)
    throw core::InvalidParameter(isa.empty() ? std::string("--engine batched: this machine has no AVX2 (--engine scalar runs it)")
                                             : fmt::format("batched kernel '{}': not one this machine runs", isa));
}

}  // namespace smcv::analysis
