# Chapter 3: the filter model and covariance helpers shared by the filters, then one target per filter.
smcv_library(estimators_common SOURCES common/covariance.cpp DEPS smcv::core smcv::plants fmt::fmt)
smcv_library(estimators_svsf SOURCES svsf/svsf.cpp DEPS smcv::estimators_common)
smcv_library(estimators_kalman SOURCES kalman/ekf.cpp DEPS smcv::estimators_common)
smcv_library(estimators_combined SOURCES combined/combined_filter.cpp DEPS smcv::estimators_common)
# Chapter 4: the local linear (NARX) model, its state-space form and its Kalman-filter identification.
smcv_library(estimators_narx SOURCES narx/narx_model.cpp narx/narx_identifier.cpp DEPS smcv::estimators_common)
