smcv_library(analysis_common
  SOURCES yaml_node.cpp scenario_schema.cpp schema_docs.cpp output_files.cpp campaign_store.cpp claims.cpp section_claims.cpp interrupt.cpp scenario_file.cpp json_helpers.cpp campaign_runner.cpp distributed_jobs.cpp command_output.cpp study.cpp
    registry.cpp thesis_reference.cpp method_check.cpp junit.cpp progress.cpp robustness_search.cpp gain_search.cpp mpi_session.cpp
  DEPS smcv::core yaml-cpp nlohmann_json::nlohmann_json fmt::fmt PRIVATE_DEPS OpenMP::OpenMP_CXX PkgConfig::NLOPT)
# step_timing: `smcverify bench` on Google Benchmark (a study's timed steps).
smcv_library(step_timing SOURCES step_timing.cpp DEPS smcv::analysis_common PRIVATE_DEPS benchmark::benchmark)
target_compile_definitions(smcv_analysis_common PRIVATE SMCV_VERSION="${PROJECT_VERSION}")
if(SMCV_WITH_MPI)
  target_link_libraries(smcv_analysis_common PRIVATE MPI::MPI_CXX)
  target_compile_definitions(smcv_analysis_common PRIVATE SMCV_HAVE_MPI)
endif()
