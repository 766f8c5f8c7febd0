# cli: the command line on any registry (a user's executable links it with its own studies);
# smcverify: the command line on the suite's own studies.
smcv_library(cli SOURCES run.cpp scenario_dir.cpp DEPS smcv::report PRIVATE_DEPS CLI11::CLI11)
target_compile_definitions(smcv_cli PRIVATE SMCV_VERSION="${PROJECT_VERSION}")
add_executable(smcverify main.cpp)
target_link_libraries(smcverify PRIVATE smcv::cli smcv::studies)
target_compile_features(smcverify PRIVATE cxx_std_20)
target_compile_options(smcverify PRIVATE ${SMCV_WARNINGS})
set_target_properties(smcverify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
