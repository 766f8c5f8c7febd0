# Chapter 4, Section 4.1: the three-tank experiment on the identified local model.
smcv_library(study_model_free SOURCES three_tank_experiment.cpp DEPS smcv::controllers_model_free smcv::plants)
