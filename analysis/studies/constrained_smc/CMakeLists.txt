smcv_library(study_constrained_smc
  SOURCES scenario.cpp robot_bounds.cpp robot_simulation.cpp robot_json.cpp campaign.cpp robot_report.cpp falsify.cpp study.cpp
    batched_simulation.cpp batched_kernel_avx2.cpp batched_kernel_avx512bw.cpp
  DEPS smcv::analysis_common smcv::report_parts smcv::proofs_csmc smcv::controllers_csmc)

# The batched engine's kernels: one per instruction set, chosen at run time (batched_simulation.cpp);
# no contraction into FMA, so that their sums and products round as the scalar engine's.
set_source_files_properties(batched_kernel_avx2.cpp batched_kernel_avx512bw.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_property(SOURCE batched_kernel_avx2.cpp APPEND PROPERTY COMPILE_OPTIONS "-mavx2")
# xsimd's avx512bw is F + CD + DQ + BW (Skylake-SP and later; xsimd 8.1 declares avx512cd's registers
# only with BW): DQ converts double <-> int64 in one instruction (2^n in pow's exp), which an avx512f
# kernel does lane by lane (BM_SimulateBatch 19.5 against 20.7 ns per run-step). Eigen requires -mfma
# beside -mavx512f; GCC 12 (bug 105593) warns inside avx512fintrin.h.
set_property(SOURCE batched_kernel_avx512bw.cpp APPEND PROPERTY COMPILE_OPTIONS
  "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mfma;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized;-Wno-maybe-uninitialized>")
# xsimd is header-only; Debian's xsimd target also links "xtl", which Debian 12 does not package, so
# the kernels take its headers only (nothing of it in the exported link interface).
target_include_directories(smcv_study_constrained_smc SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
