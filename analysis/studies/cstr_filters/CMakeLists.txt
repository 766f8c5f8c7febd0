smcv_library(study_cstr_filters
  SOURCES scenario.cpp filter_setting.cpp filter_tuning.cpp report.cpp study.cpp
  DEPS smcv::analysis_common smcv::report_parts smcv::proofs_check_filters
  PRIVATE_DEPS PkgConfig::NLOPT OpenMP::OpenMP_CXX)
