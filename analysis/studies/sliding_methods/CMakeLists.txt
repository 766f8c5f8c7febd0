# Chapter 2: the sliding-mode methods' bound checks as a study (verify, report).
smcv_library(study_sliding_methods SOURCES method_checks.cpp discretization_comparison.cpp scenario.cpp report.cpp study.cpp
  DEPS smcv::controllers_linear_smc smcv::controllers_relay_smc smcv::controllers_terminal_smc smcv::controllers_higher_order_smc smcv::controllers_adaptive_smc smcv::proofs_check_constrained_smc smcv::analysis_common
       smcv::report_parts)
