add_executable(smcv_bench smcv_bench.cpp)
target_link_libraries(smcv_bench PRIVATE smcv::analysis benchmark::benchmark)
target_compile_features(smcv_bench PRIVATE cxx_std_20)
target_compile_definitions(smcv_bench PRIVATE SMCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
