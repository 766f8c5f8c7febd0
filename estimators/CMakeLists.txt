smcv_library(estimators
  SOURCES svsf.cpp ekf.cpp covariance.cpp combined_filter.cpp
  DEPS smcv::core smcv::plants fmt::fmt)
