# Chapter 4, Section 4.1: the three-tank experiment on the identified local model, its scenario
# reader, `smcverify compare` and the report section.
smcv_library(study_model_free
  SOURCES three_tank_experiment.cpp scenario.cpp compare.cpp report.cpp study.cpp
  DEPS smcv::controllers_model_free smcv::estimators_narx smcv::plants smcv::analysis_common smcv::report_parts)
