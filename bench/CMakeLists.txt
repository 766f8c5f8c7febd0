add_executable(smcv_bench smcv_bench.cpp)
target_link_libraries(smcv_bench PRIVATE smcv::study_hrc_safety smcv::study_siso_csmc smcv::study_cstr_filters smcv::controllers_model_free smcv::estimators_narx
  smcv::study_model_free smcv::study_cm_smc smcv::proofs_check_common smcv::controllers_linear_smc smcv::controllers_relay_smc smcv::controllers_higher_order_smc smcv::controllers_terminal_smc
  smcv::estimators_sliding_observers
  benchmark::benchmark)
target_compile_features(smcv_bench PRIVATE cxx_std_20)
target_compile_options(smcv_bench PRIVATE ${SMCV_WARNINGS})
target_compile_definitions(smcv_bench PRIVATE SMCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
