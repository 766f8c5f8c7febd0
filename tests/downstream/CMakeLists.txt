# A downstream project built against an installed smcverify (tests/downstream/check.cmake drives it).
cmake_minimum_required(VERSION 3.25)
project(smcverify_downstream LANGUAGES CXX)
# One component: only the packages study_constrained_smc needs are found (no CGAL, ALGLIB, SLICOT, CSDP).
find_package(smcverify 0.1 REQUIRED COMPONENTS study_constrained_smc)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE smcv::study_constrained_smc)
