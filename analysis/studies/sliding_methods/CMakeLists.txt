# Chapter 2 (and Algorithm 1 with m inputs, Section 4.2): the sliding-mode methods' bound checks as a study (verify, report).
smcv_library(study_sliding_methods SOURCES method_checks.cpp cm_smc_channels.cpp discretization_comparison.cpp scenario.cpp report.cpp study.cpp
  DEPS smcv::controllers_linear_smc smcv::controllers_relay_smc smcv::controllers_terminal_smc smcv::controllers_higher_order_smc smcv::controllers_adaptive_smc smcv::proofs_check_constrained_smc smcv::proofs_check_model_free smcv::analysis_common
       smcv::report_parts)
