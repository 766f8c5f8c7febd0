# One line per suite; labels: unit, property, regression, slow (CI runs all but slow).
function(smcv_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE smcv::analysis GTest::gtest_main)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_definitions(${name} PRIVATE
    SMCV_BINARY="$<TARGET_FILE:smcverify>" SMCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${label}")
endfunction()

smcv_test(test_core unit)
smcv_test(test_two_link_robot unit)
smcv_test(test_csmc unit)
smcv_test(test_stop_zone unit)
smcv_test(test_bounds regression)
smcv_test(test_property_siso property)
smcv_test(test_cli_bad_input unit)
smcv_test(test_campaign regression)
smcv_test(test_report regression)
add_dependencies(test_cli_bad_input smcverify)
# Benchmark 1.7 has no --benchmark_dry_run: one minimal pass over every benchmark instead.
add_test(NAME bench_dry_run COMMAND smcv_bench --benchmark_min_time=0.0001)
set_tests_properties(bench_dry_run PROPERTIES LABELS unit)
