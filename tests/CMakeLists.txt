# One line per suite: the libraries it tests and its label (unit, property, regression, slow; CI runs
# all but slow). gtest_discover_tests makes every TEST a ctest entry of its own.
include(GoogleTest)
function(smcv_test name label)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LINKS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} GTest::gtest_main)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_options(${name} PRIVATE ${SMCV_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    SMCV_BINARY="$<TARGET_FILE:smcverify>" SMCV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(timeout 300)
  if(ARG_TIMEOUT)
    set(timeout ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" TIMEOUT ${timeout} DISCOVERY_TIMEOUT 30)
  if(label STREQUAL "unit" OR label STREQUAL "property")
    set_property(GLOBAL APPEND PROPERTY SMCV_UNIT_PROPERTY_TESTS ${name})
  endif()
endfunction()

smcv_test(test_core unit LINKS smcv::core)
smcv_test(test_scalar_ops unit LINKS smcv::controllers_constrained_smc)
target_include_directories(test_scalar_ops SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
smcv_test(test_two_link_robot unit LINKS smcv::plants)
smcv_test(test_csmc unit LINKS smcv::controllers_constrained_smc)
smcv_test(test_stop_zone unit LINKS smcv::proofs_check_safety)
smcv_test(test_safety_bounds regression LINKS smcv::proofs_check_safety)
smcv_test(test_safety_controller unit LINKS smcv::controllers_safety)
smcv_test(test_estimators property LINKS smcv::estimators_svsf smcv::estimators_kalman smcv::estimators_combined)
smcv_test(test_bounds regression LINKS smcv::study_constrained_smc)
smcv_test(test_robot_design property LINKS smcv::study_constrained_smc)
smcv_test(test_step_timing unit LINKS smcv::step_timing)
smcv_test(test_interval unit LINKS smcv::numerics)
smcv_test(test_box_qp property LINKS smcv::numerics)
smcv_test(test_interval_jet property LINKS smcv::numerics smcv::controllers_constrained_smc)
smcv_test(test_references unit LINKS smcv::controllers_constrained_smc smcv::estimators_svsf smcv::estimators_kalman smcv::estimators_combined)
smcv_test(test_property_siso property LINKS smcv::proofs_check_constrained_smc)
smcv_test(test_sampling_tolerance unit LINKS smcv::proofs_check_constrained_smc)
smcv_test(test_model_free property LINKS smcv::controllers_model_free smcv::estimators_narx smcv::plants smcv::proofs_check_common)
smcv_test(test_three_tank_experiment regression LINKS smcv::study_model_free)
smcv_test(test_cstr_cm_smc regression LINKS smcv::study_cm_smc)
smcv_test(test_adaptive_smc property LINKS smcv::controllers_adaptive_smc smcv::proofs_check_model_free)
smcv_test(test_slicot unit LINKS smcv::numerics_slicot)
smcv_test(test_output_feedback property LINKS smcv::study_sliding_methods)
smcv_test(test_multi_input_cm_smc property LINKS smcv::study_sliding_methods)
smcv_test(test_linear_smc property LINKS smcv::study_sliding_methods TIMEOUT 900)   # integral tracking: 23 s in Release, 316 s under ASan
smcv_test(test_fast_terminal property LINKS smcv::study_sliding_methods)
smcv_test(test_mimo_relay property LINKS smcv::study_sliding_methods)
smcv_test(test_super_twisting property LINKS smcv::study_sliding_methods)
smcv_test(test_arbitrary_order property LINKS smcv::study_sliding_methods)
smcv_test(test_edwards_shtessel property LINKS smcv::study_sliding_methods)
smcv_test(test_sliding_observers property LINKS smcv::study_sliding_observers)
smcv_test(test_input_affine_observer property LINKS smcv::study_sliding_observers)
smcv_test(test_incremona property LINKS smcv::study_incremona)
smcv_test(test_discretization unit LINKS smcv::study_sliding_methods)
smcv_test(test_cli_bad_input unit LINKS nlohmann_json::nlohmann_json fmt::fmt)
smcv_test(test_junit unit LINKS smcv::analysis_common)
smcv_test(test_claims unit LINKS smcv::analysis_common)
smcv_test(test_plant_study property LINKS smcv::plant_study)
# muParser: the second evaluator of the scenario files' expressions (tests only).
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
smcv_test(test_expression_plant regression LINKS smcv::study_plant PkgConfig::MUPARSER)
smcv_test(test_registry unit LINKS smcv::studies)
smcv_test(test_scenario_schema unit LINKS smcv::studies)
smcv_test(test_sampled_loop unit LINKS smcv::analysis_common smcv::plants)
target_include_directories(test_sampled_loop SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
smcv_test(test_progress unit LINKS smcv::analysis_common)
add_dependencies(test_cli_bad_input smcverify)
smcv_test(test_campaign_store regression TIMEOUT 900)
add_dependencies(test_campaign_store smcverify)
smcv_test(test_exit_codes regression)
smcv_test(test_thesis_rows regression LINKS nlohmann_json::nlohmann_json)
add_dependencies(test_thesis_rows smcverify)
add_dependencies(test_exit_codes smcverify)
smcv_test(test_campaign regression LINKS smcv::study_constrained_smc)
smcv_test(test_batched_engine regression LINKS smcv::study_constrained_smc)
smcv_test(test_batched_sanitized property LINKS smcv::study_hrc_safety)
smcv_test(test_batched_safety regression LINKS smcv::study_hrc_safety)
smcv_test(test_safety_campaign regression LINKS smcv::study_hrc_safety)
smcv_test(test_report regression LINKS smcv::report smcv::studies)
smcv_test(test_decimation unit LINKS smcv::report_parts)
smcv_test(test_falsify regression LINKS smcv::study_constrained_smc smcv::study_hrc_safety)
smcv_test(test_csmc_enclosure property LINKS smcv::study_siso_csmc)
smcv_test(test_reach regression LINKS smcv::study_siso_csmc)
smcv_test(test_filter_tuning regression LINKS smcv::study_cstr_filters)
smcv_test(test_filter_tuning_full slow LINKS smcv::study_cstr_filters TIMEOUT 1800)

# `make sanitize` builds only what the unit and property suites need (and smcverify for the CLI tests).
get_property(unit_property_tests GLOBAL PROPERTY SMCV_UNIT_PROPERTY_TESTS)
add_custom_target(unit_property_tests)
add_dependencies(unit_property_tests ${unit_property_tests} smcverify)

# Benchmark 1.7 has no --benchmark_dry_run: one minimal pass over every benchmark instead.
add_test(NAME bench_dry_run COMMAND smcv_bench --benchmark_min_time=0.0001)
set_tests_properties(bench_dry_run PROPERTIES LABELS unit)

# The folder READMEs describe the tree; the check's self-test plants faults it must report.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME readmes COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_readmes.py ${PROJECT_SOURCE_DIR})
add_test(NAME readmes_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_readmes.py --self-test)
set_tests_properties(readmes readmes_self_test PROPERTIES LABELS unit)
add_test(NAME cli_reference COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/cli_reference.py
                                    $<TARGET_FILE:smcverify> --check ${PROJECT_SOURCE_DIR}/docs/cli-reference.md)
set_tests_properties(cli_reference PROPERTIES LABELS unit)
add_test(NAME equation_map COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/equation_map.py ${PROJECT_SOURCE_DIR}
                                   --check ${PROJECT_SOURCE_DIR}/docs/equations.md)
add_test(NAME equation_map_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/equation_map.py --self-test)
set_tests_properties(equation_map equation_map_self_test PROPERTIES LABELS unit)
add_test(NAME bench_check_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/bench_check.py --self-test)
set_tests_properties(bench_check_self_test PROPERTIES LABELS unit)

# The shipped scenarios against the JSON Schema of `smcverify schema`, by an independent validator
# (Debian's python3-jsonschema; the first interpreter that has it and PyYAML).
foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  execute_process(COMMAND ${candidate} -c "import jsonschema, yaml" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(missing EQUAL 0)
    set(SMCV_SCHEMA_PYTHON ${candidate})
    break()
  endif()
endforeach()
if(NOT SMCV_SCHEMA_PYTHON)
  message(FATAL_ERROR "no Python with jsonschema and yaml: install python3-jsonschema python3-yaml (scripts/deps.sh)")
endif()
add_test(NAME scenarios_json_schema
         COMMAND ${SMCV_SCHEMA_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/validate_scenarios.py $<TARGET_FILE:smcverify>
                 ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(scenarios_json_schema PROPERTIES LABELS unit)


# MPI: the campaign across 3 ranks equals the threaded one, also resumed; so does tune.
if(SMCV_WITH_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi_campaign_matches_threads
           COMMAND ${CMAKE_COMMAND} -DSMCVERIFY=$<TARGET_FILE:smcverify> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/prop16_A_to_B.yaml -DOUT=${PROJECT_BINARY_DIR}/mpi_check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/run.cmake)
  # OpenMPI refuses root unless told; CI runs as root.
  add_test(NAME mpi_tune_matches_threads
           COMMAND ${CMAKE_COMMAND} -DSMCVERIFY=$<TARGET_FILE:smcverify> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/cstr_filters.yaml -DOUT=${PROJECT_BINARY_DIR}/mpi_tune_check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/tune.cmake)
  # OpenMPI refuses root unless told; CI runs as root.
  set_tests_properties(mpi_campaign_matches_threads mpi_tune_matches_threads PROPERTIES LABELS regression TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The installed tree, moved elsewhere, runs `smcverify report` and serves find_package(smcverify).
add_test(NAME install_moved_tree_and_downstream_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/downstream_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.cmake)
set_tests_properties(install_moved_tree_and_downstream_project PROPERTIES LABELS regression TIMEOUT 600
                     FIXTURES_SETUP installed_report)

# The default report the moved tree wrote above, opened in Debian's Chromium through playwright-core
# (tests/browser/README.md); `ctest -R report_in_browser` runs the install test first.
find_program(SMCV_NODE node REQUIRED)
add_test(NAME report_in_browser
         COMMAND ${CMAKE_COMMAND} -DNODE=${SMCV_NODE} -DSCRIPT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/browser
                 -DREPORT=${PROJECT_BINARY_DIR}/downstream_check/report -P ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.cmake)
set_tests_properties(report_in_browser PROPERTIES LABELS regression TIMEOUT 900 FIXTURES_REQUIRED installed_report)

option(SMCV_FUZZ "build the libFuzzer target over the scenario readers (clang, `fuzz` preset)" OFF)
if(SMCV_FUZZ)
  add_subdirectory(fuzz)
endif()

# The gantry crane example (examples/gantry_crane) built in the tree: the plant study's tests run it;
# the downstream test builds the same sources against the installed tree.
add_executable(crane_smcverify ${PROJECT_SOURCE_DIR}/examples/gantry_crane/main.cpp)
target_link_libraries(crane_smcverify PRIVATE smcv::plant_study smcv::cli smcv::studies)
target_compile_options(crane_smcverify PRIVATE ${SMCV_WARNINGS})
set_target_properties(crane_smcverify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
