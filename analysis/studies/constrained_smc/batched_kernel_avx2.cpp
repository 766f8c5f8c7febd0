// The batched kernel for avx2 (compiled with its ISA flags, analysis/studies/constrained_smc/CMakeLists.txt).
#include "analysis/studies/constrained_smc/batched_kernel_impl.hpp"

namespace smcv::analysis {
SMCV_BATCHED_KERNEL(xsimd::avx2);
}  // namespace smcv::analysis
