// The safety kernel for avx512bw (compiled with its ISA flags: smcv_batch_kernels in the top CMakeLists.txt).
#include "analysis/studies/hrc_safety/safety_kernel_impl.hpp"

namespace smcv::analysis {
SMCV_SAFETY_KERNEL(xsimd::avx512bw);
}  // namespace smcv::analysis
