smcv_library(study_siso_csmc
  SOURCES siso_scenario.cpp siso_loop.cpp siso_campaign.cpp siso_falsify.cpp reach.cpp siso_json.cpp siso_report.cpp study.cpp
  DEPS smcv::analysis_common smcv::report_parts smcv::study_constrained_smc smcv::proofs_csmc smcv::controllers_csmc)
