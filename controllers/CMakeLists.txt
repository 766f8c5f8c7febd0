smcv_library(controllers SOURCES csmc.cpp DEPS smcv::core smcv::plants)
