// The batched kernel for avx512bw (compiled with its ISA flags, analysis/studies/constrained_smc/CMakeLists.txt).
#include "analysis/studies/constrained_smc/batched_kernel_impl.hpp"

namespace smcv::analysis {
SMCV_BATCHED_KERNEL(xsimd::avx512bw);
}  // namespace smcv::analysis
