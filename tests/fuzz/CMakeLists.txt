# The scenario-reader fuzzer (configure with the `fuzz` preset: clang, libFuzzer, ASan + UBSan).
add_executable(scenario_reader_fuzzer scenario_reader_fuzzer.cpp)
target_link_libraries(scenario_reader_fuzzer PRIVATE smcv::studies)
target_compile_features(scenario_reader_fuzzer PRIVATE cxx_std_20)
target_compile_options(scenario_reader_fuzzer PRIVATE ${SMCV_WARNINGS} -fsanitize=fuzzer)
target_link_options(scenario_reader_fuzzer PRIVATE -fsanitize=fuzzer)
