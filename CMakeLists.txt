cmake_minimum_required(VERSION 3.25)
project(smcverify VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
include(GNUInstallDirs)

# The tests and benchmarks (GoogleTest, Google Benchmark, Python, Node.js for the browser test); off,
# the libraries and smcverify build with their own dependencies alone. Declared before CGAL, whose
# CGAL_add_test.cmake declares the same option with OFF.
option(BUILD_TESTING "build the tests and the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
# xsimd (Debian libxsimd-dev): the batched campaign engine's vectors and sin, cos, pow.
find_package(xsimd 8 REQUIRED)
# MPI (Debian libopenmpi-dev): campaigns across ranks under mpirun / srun; optional, on when found.
find_package(MPI COMPONENTS CXX QUIET)
option(SMCV_WITH_MPI "distribute verify campaigns over MPI ranks" ${MPI_CXX_FOUND})
# Google Benchmark (Debian libbenchmark-dev): `smcverify bench` and the benchmarks.
find_package(benchmark REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(ALGLIB REQUIRED)   # cmake/FindALGLIB.cmake
find_package(SLICOT REQUIRED)   # cmake/FindSLICOT.cmake
find_package(CSDP REQUIRED)     # cmake/FindCSDP.cmake

# Every target, libraries, tests and benchmarks alike, compiles with these warnings.
set(SMCV_WARNINGS -Wall -Wextra -Wpedantic)

# One helper so every library target gets the same standard, warnings, include root and install
# export. A folder without sources is an INTERFACE (header-only) target. DEPS are public, PRIVATE_DEPS
# are used only inside the target's sources (CGAL, Ipopt, NLopt).
function(smcv_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(include_root $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/smcverify>)
  if(ARG_SOURCES)
    add_library(smcv_${name} ${ARG_SOURCES})
    target_compile_features(smcv_${name} PUBLIC cxx_std_20)
    target_include_directories(smcv_${name} PUBLIC ${include_root})
    target_compile_options(smcv_${name} PRIVATE ${SMCV_WARNINGS})
    target_link_libraries(smcv_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  else()
    add_library(smcv_${name} INTERFACE)
    target_compile_features(smcv_${name} INTERFACE cxx_std_20)
    target_include_directories(smcv_${name} INTERFACE ${include_root})
    target_link_libraries(smcv_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(smcv::${name} ALIAS smcv_${name})
  set_property(GLOBAL APPEND PROPERTY SMCV_LIBRARIES ${name})
  set_target_properties(smcv_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS smcv_${name} EXPORT smcverifyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# The batched engines' kernels of `target`: one source compiled for AVX2, one for AVX-512,
# chosen at run time (analysis/studies/constrained_smc/batched_dispatch.hpp); no contraction into FMA,
# so that their sums and products round as the scalar engine's. xsimd's avx512bw is F + CD + DQ + BW
# (Skylake-SP and later; xsimd 8.1 declares avx512cd's registers only with BW): DQ converts double <->
# int64 in one instruction (2^n in pow's exp), which an avx512f kernel does lane by lane
# (BM_SimulateBatch 19.5 against 20.7 ns per run-step). Eigen requires -mfma beside -mavx512f; GCC 12
# (bug 105593) warns inside avx512fintrin.h. xsimd is header-only; Debian's xsimd target also links
# "xtl", which Debian 12 does not package, so the kernels take its headers only. GCC's scheduling
# before register allocation (off by default on x86) interleaves a step's long, independent chains (the
# next step's pow and sincos) with the rest of the step (BM_SimulateBatch 14.5 -> 14.1 ns per run-step).
function(smcv_batch_kernels target avx2_source avx512_source)
  set_source_files_properties(${avx2_source} ${avx512_source}
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-fschedule-insns;-fsched-pressure>")
  set_property(SOURCE ${avx2_source} APPEND PROPERTY COMPILE_OPTIONS "-mavx2")
  set_property(SOURCE ${avx512_source} APPEND PROPERTY COMPILE_OPTIONS
    "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mfma;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized;-Wno-maybe-uninitialized>")
  target_include_directories(${target} SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
endfunction()

add_subdirectory(core)
add_subdirectory(plants)
add_subdirectory(numerics)
add_subdirectory(controllers)
add_subdirectory(estimators)
add_subdirectory(proofs_check)
add_subdirectory(analysis)

# The built-in scenarios sit beside the executable in the build tree as they do in an installed
# tree (share/smcverify/scenarios), so `smcverify report` finds them without an absolute path.
file(GLOB SMCV_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${SMCV_SCENARIOS})
  get_filename_component(file ${scenario} NAME)
  configure_file(${scenario} ${PROJECT_BINARY_DIR}/share/smcverify/scenarios/${file} COPYONLY)
endforeach()

# cmake --install: bin/smcverify, share/smcverify/scenarios, the headers and libraries, and a package
# config so that find_package(smcverify) gives smcv::<target> to a downstream project.
install(TARGETS smcverify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SMCV_SCENARIOS} scenarios/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/smcverify/scenarios)
install(DIRECTORY core plants numerics controllers estimators proofs_check analysis
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/smcverify FILES_MATCHING PATTERN "*.hpp")
# find_package(smcverify COMPONENTS ...): each library is a component; the package config finds only
# the external packages the requested components need (the transitive closure of their links).
set(SMCV_PACKAGE_OF_Eigen3::Eigen Eigen3)
set(SMCV_PACKAGE_OF_Boost::boost Boost)
set(SMCV_PACKAGE_OF_CGAL::CGAL CGAL)
set(SMCV_PACKAGE_OF_PkgConfig::IPOPT IPOPT)
set(SMCV_PACKAGE_OF_PkgConfig::NLOPT NLOPT)
set(SMCV_PACKAGE_OF_yaml-cpp yaml-cpp)
set(SMCV_PACKAGE_OF_fmt::fmt fmt)
set(SMCV_PACKAGE_OF_nlohmann_json::nlohmann_json nlohmann_json)
set(SMCV_PACKAGE_OF_OpenMP::OpenMP_CXX OpenMP)
set(SMCV_PACKAGE_OF_MPI::MPI_CXX MPI)
set(SMCV_PACKAGE_OF_ALGLIB::ALGLIB ALGLIB)
set(SMCV_PACKAGE_OF_SLICOT::SLICOT SLICOT)
set(SMCV_PACKAGE_OF_CSDP::CSDP CSDP)
set(SMCV_PACKAGE_OF_CLI11::CLI11 CLI11)
set(SMCV_PACKAGE_OF_benchmark::benchmark benchmark)
get_property(SMCV_LIBRARY_NAMES GLOBAL PROPERTY SMCV_LIBRARIES)
set(SMCV_COMPONENTS_FILE "")
foreach(name ${SMCV_LIBRARY_NAMES})
  get_target_property(links smcv_${name} INTERFACE_LINK_LIBRARIES)
  get_target_property(type smcv_${name} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(private smcv_${name} LINK_LIBRARIES)
    list(APPEND links ${private})
  endif()
  set(internal "")
  set(external "")
  foreach(link ${links})
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
    if(link MATCHES "^smcv::(.*)$")
      list(APPEND internal ${CMAKE_MATCH_1})
    elseif(DEFINED SMCV_PACKAGE_OF_${link})
      list(APPEND external ${SMCV_PACKAGE_OF_${link}})
    elseif(link AND NOT link MATCHES "^-|NOTFOUND$")
      message(FATAL_ERROR "smcv_${name} links ${link}: name its package in SMCV_PACKAGE_OF_ (CMakeLists.txt)")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES internal)
  list(REMOVE_DUPLICATES external)
  string(APPEND SMCV_COMPONENTS_FILE "set(smcverify_links_${name} \"${internal}\")\nset(smcverify_packages_${name} \"${external}\")\n")
endforeach()
string(REPLACE ";" " " SMCV_COMPONENT_LIST "${SMCV_LIBRARY_NAMES}")
file(WRITE ${PROJECT_BINARY_DIR}/smcverifyComponents.cmake
     "# Generated: each component's smcverify links and external packages.\nset(smcverify_all_components ${SMCV_COMPONENT_LIST})\n${SMCV_COMPONENTS_FILE}")

include(CMakePackageConfigHelpers)
set(SMCV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/smcverify)
install(EXPORT smcverifyTargets NAMESPACE smcv:: DESTINATION ${SMCV_CMAKE_DIR})
configure_package_config_file(cmake/smcverifyConfig.cmake.in ${PROJECT_BINARY_DIR}/smcverifyConfig.cmake
                              INSTALL_DESTINATION ${SMCV_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/smcverifyConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/smcverifyConfig.cmake ${PROJECT_BINARY_DIR}/smcverifyConfigVersion.cmake
              ${PROJECT_BINARY_DIR}/smcverifyComponents.cmake
              cmake/FindALGLIB.cmake cmake/FindSLICOT.cmake cmake/FindCSDP.cmake DESTINATION ${SMCV_CMAKE_DIR})

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
