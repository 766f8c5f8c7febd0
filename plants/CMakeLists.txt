smcv_library(plants SOURCES two_link_robot.cpp cstr.cpp cstr_dataset.cpp DEPS smcv::core)
