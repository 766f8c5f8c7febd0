# cmake -DBUILD_DIR=<build tree> -DWORK_DIR=<scratch> -P check.cmake
# Installs the build tree, moves the installed tree, builds tests/downstream against it with
# find_package(smcverify COMPONENTS study_constrained_smc) (and checks that nothing else was searched), runs it, and runs the moved tree's `smcverify report` (which must find
# its built-in scenarios beside itself, not at a build-time path).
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
run(${WORK_DIR}/moved/bin/smcverify report --runs 2 --quiet --out ${WORK_DIR}/report)
foreach(file report.json report.md index.html)
  if(NOT EXISTS ${WORK_DIR}/report/${file})
    message(FATAL_ERROR "the moved tree's report wrote no ${file}")
  endif()
endforeach()
