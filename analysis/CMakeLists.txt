smcv_library(analysis
  SOURCES scenario.cpp robot_bounds.cpp robot_simulation.cpp obstacle_motion.cpp safety_simulation.cpp cstr_scenario.cpp filter_setting.cpp filter_tuning.cpp filter_theorems.cpp campaign.cpp json_output.cpp report_parts.cpp safety_report.cpp cstr_report.cpp report.cpp
  DEPS smcv::proofs_check smcv::controllers smcv::estimators yaml-cpp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PkgConfig::NLOPT)
add_subdirectory(cli)
target_compile_definitions(smcv_analysis PRIVATE SMCV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
