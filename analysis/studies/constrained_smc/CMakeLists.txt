smcv_library(study_constrained_smc
  SOURCES scenario.cpp robot_bounds.cpp simulation.cpp results_json.cpp campaign.cpp report.cpp falsify.cpp gain_design.cpp robot_design.cpp study.cpp
    batched_simulation.cpp batched_kernel_avx2.cpp batched_kernel_avx512bw.cpp
  DEPS smcv::analysis_common smcv::report_parts smcv::proofs_check_constrained_smc smcv::controllers_constrained_smc
  PRIVATE_DEPS smcv::step_timing)

smcv_batch_kernels(smcv_study_constrained_smc batched_kernel_avx2.cpp batched_kernel_avx512bw.cpp)
