add_executable(smcverify main.cpp)
target_link_libraries(smcverify PRIVATE smcv::analysis CLI11::CLI11)
target_compile_features(smcverify PRIVATE cxx_std_20)
set_target_properties(smcverify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
