smcv_library(plants SOURCES two_link_robot.cpp cstr.cpp DEPS smcv::core)
