# cmake -DBUILD_DIR=<build tree> -DWORK_DIR=<scratch> -P check.cmake
# Installs the build tree, moves the installed tree, builds tests/downstream against it with
# find_package(smcverify COMPONENTS study_constrained_smc) (and checks that nothing else was searched), runs it, and runs the moved tree's `smcverify report` (which must find
# its built-in scenarios beside itself, not at a build-time path: the report the browser test opens), and builds
# and runs examples/gantry_crane against it.
foreach(var BUILD_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGV}\n${out}\n${err}")
  endif()
  message(STATUS "ok: ${ARGV}\n${out}")
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
file(RENAME ${WORK_DIR}/prefix ${WORK_DIR}/moved)
run(${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/moved
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# The component's closure needs no CGAL, ALGLIB, SLICOT or CSDP: the package config did not look for them.
file(READ ${WORK_DIR}/build/CMakeCache.txt cache)
foreach(unneeded CGAL_DIR ALGLIB_LIBRARY SLICOT_LIBRARY CSDP_LIBRARY)
  if(cache MATCHES "${unneeded}:")
    message(FATAL_ERROR "find_package(smcverify COMPONENTS study_constrained_smc) searched ${unneeded}")
  endif()
endforeach()
run(${WORK_DIR}/build/downstream ${WORK_DIR}/moved/share/smcverify/scenarios/prop16_A_to_B.yaml)
# The gantry crane example (a plant no thesis example covers) built against the moved tree: its own
# smcverify certifies the bracket and the bounds, runs a campaign and falsification, and refuses bad input.
run(${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/../../examples/gantry_crane -B ${WORK_DIR}/crane -DCMAKE_PREFIX_PATH=${WORK_DIR}/moved
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/crane)
set(crane_scenario ${CMAKE_CURRENT_LIST_DIR}/../../examples/gantry_crane/crane_move.yaml)
run(${WORK_DIR}/crane/crane_smcverify bounds ${crane_scenario})
run(${WORK_DIR}/crane/crane_smcverify verify ${crane_scenario} --runs 8 --quiet)
run(${WORK_DIR}/crane/crane_smcverify falsify ${crane_scenario} --budget 8 --quiet)
run(${WORK_DIR}/crane/crane_smcverify reach ${crane_scenario} --steps 20 --quiet)
run(${WORK_DIR}/crane/crane_smcverify verify ${CMAKE_CURRENT_LIST_DIR}/../../examples/gantry_crane/crane_relay.yaml --runs 4 --quiet)
file(READ ${crane_scenario} crane_text)
string(REPLACE "mu_r: 2" "mu_rr: 2" crane_text "${crane_text}")
file(WRITE ${WORK_DIR}/crane_bad.yaml "${crane_text}")
execute_process(COMMAND ${WORK_DIR}/crane/crane_smcverify bounds ${WORK_DIR}/crane_bad.yaml RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "mu_rr")
  message(FATAL_ERROR "crane_smcverify on an unknown key: exit ${code}, ${err} (expected 2 naming mu_rr)")
endif()
# At 3 runs per campaign: the report the browser test (tests/browser/) opens.
run(${WORK_DIR}/moved/bin/smcverify report --runs 3 --quiet --out ${WORK_DIR}/report)
foreach(file report.json report.md index.html)
  if(NOT EXISTS ${WORK_DIR}/report/${file})
    message(FATAL_ERROR "the moved tree's report wrote no ${file}")
  endif()
endforeach()
