smcv_library(plants SOURCES two_link_robot.cpp cstr.cpp cstr_dataset.cpp three_tank.cpp narx_model.cpp expression.cpp DEPS smcv::core fmt::fmt)
