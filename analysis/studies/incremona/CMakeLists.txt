# Section 5.1.1: Incremona et al.'s constrained SMC against Algorithm 3 as a study (verify, compare, report).
smcv_library(study_incremona SOURCES incremona_runs.cpp scenario.cpp report.cpp study.cpp
  DEPS smcv::controllers_constrained_smc smcv::proofs_check_constrained_smc smcv::analysis_common smcv::report_parts smcv::study_constrained_smc)
