smcv_library(study_hrc_safety
  SOURCES scenario.cpp obstacle_motion.cpp simulation.cpp results_json.cpp campaign.cpp
          report.cpp falsify.cpp study.cpp safety_batched.cpp safety_kernel_avx2.cpp safety_kernel_avx512bw.cpp
  DEPS smcv::study_constrained_smc smcv::proofs_check_safety smcv::controllers_safety PRIVATE_DEPS smcv::step_timing)

smcv_batch_kernels(smcv_study_hrc_safety safety_kernel_avx2.cpp safety_kernel_avx512bw.cpp)
