# Chapter 3 estimators (SVSF, EKF, combined filter) arrive with issue 4; the interface target keeps
# the layer map of DESIGN.md complete until then.
add_library(smcv_estimators INTERFACE)
add_library(smcv::estimators ALIAS smcv_estimators)
target_link_libraries(smcv_estimators INTERFACE smcv::core)
