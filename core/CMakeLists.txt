smcv_library(core SOURCES errors.cpp records.cpp DEPS Eigen3::Eigen fmt::fmt)
