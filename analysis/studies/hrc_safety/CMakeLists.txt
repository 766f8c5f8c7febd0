smcv_library(study_hrc_safety
  SOURCES safety_scenario.cpp obstacle_motion.cpp safety_simulation.cpp safety_json.cpp safety_campaign.cpp
          safety_report.cpp safety_falsify.cpp study.cpp
  DEPS smcv::study_constrained_smc smcv::proofs_safety smcv::controllers_safety)
