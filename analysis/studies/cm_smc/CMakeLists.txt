# Chapter 4, Section 4.2: the chattering-mitigated SMC on the CSTR against A-SMC, Huang's adaptation
# and the predictive controller (Table 4.3), with Theorem 6's return-time bound monitored.
smcv_library(study_cm_smc
  SOURCES cstr_experiment.cpp scenario.cpp compare.cpp report.cpp study.cpp
  DEPS smcv::controllers_model_free smcv::estimators_narx smcv::controllers_adaptive_smc smcv::proofs_check_model_free smcv::plants
       smcv::analysis_common smcv::report_parts smcv::study_model_free)
