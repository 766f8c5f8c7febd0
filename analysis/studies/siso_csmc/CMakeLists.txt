smcv_library(study_siso_csmc
  SOURCES scenario.cpp simulation.cpp campaign.cpp falsify.cpp reach.cpp results_json.cpp report.cpp study.cpp
  DEPS smcv::analysis_common smcv::report_parts smcv::study_constrained_smc smcv::proofs_check_constrained_smc smcv::controllers_constrained_smc
  PRIVATE_DEPS smcv::step_timing)
