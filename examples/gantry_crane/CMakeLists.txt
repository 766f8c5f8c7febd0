# The gantry crane example, built against an installed smcverify (tests/downstream/check.cmake builds it
# so): cmake -S examples/gantry_crane -B build-crane -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-crane
cmake_minimum_required(VERSION 3.25)
project(gantry_crane LANGUAGES CXX)
find_package(smcverify 0.1 REQUIRED COMPONENTS plant_study cli studies)
add_executable(crane_smcverify main.cpp)
target_link_libraries(crane_smcverify PRIVATE smcv::plant_study smcv::cli smcv::studies)
