smcv_library(study_plant SOURCES scenario.cpp study.cpp DEPS smcv::plant_study)
