# Chapter 2, Section 2.2: the sliding-mode observers' and the differentiator's checks as a study (verify, simulate, report).
smcv_library(study_sliding_observers
  SOURCES observer_checks.cpp input_affine_check.cpp differentiator_accuracy.cpp named_examples.cpp scenario.cpp report.cpp study.cpp
  DEPS smcv::estimators_sliding_observers smcv::analysis_common smcv::report_parts smcv::proofs_check_plant)
