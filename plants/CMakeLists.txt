smcv_library(plants SOURCES two_link_robot.cpp DEPS smcv::core)
