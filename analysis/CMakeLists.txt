smcv_library(analysis SOURCES dummy.cpp DEPS smcv::proofs_check)
