add_subdirectory(constrained_smc)
add_subdirectory(hrc_safety)
add_subdirectory(cstr_filters)
add_subdirectory(model_free)
add_subdirectory(cm_smc)
add_subdirectory(sliding_methods)
add_subdirectory(sliding_observers)
add_subdirectory(incremona)
add_subdirectory(siso_csmc)
# The registry: one line per study in registry.cpp.
smcv_library(studies SOURCES registry.cpp
  DEPS smcv::study_constrained_smc smcv::study_hrc_safety smcv::study_cstr_filters smcv::study_model_free smcv::study_cm_smc smcv::study_sliding_methods smcv::study_sliding_observers smcv::study_incremona smcv::study_siso_csmc)
