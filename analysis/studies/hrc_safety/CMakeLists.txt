smcv_library(study_hrc_safety
  SOURCES safety_scenario.cpp obstacle_motion.cpp safety_simulation.cpp safety_json.cpp safety_campaign.cpp
          safety_report.cpp safety_falsify.cpp study.cpp safety_batched.cpp safety_kernel_avx2.cpp safety_kernel_avx512bw.cpp
  DEPS smcv::study_constrained_smc smcv::proofs_safety smcv::controllers_safety)

smcv_batch_kernels(smcv_study_hrc_safety safety_kernel_avx2.cpp safety_kernel_avx512bw.cpp)
