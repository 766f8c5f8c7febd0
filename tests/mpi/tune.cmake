# mpi_tune_matches_threads: `mpirun --oversubscribe -n 3 smcverify tune` distributes the
# (training model, filter) optimizations over the ranks and writes the JSON of the threaded run, but for
# the wall times ("seconds", "total_training_s"). The comparison must see a change of the work: budget 3
# against budget 2 differs. -DSMCVERIFY, -DMPIEXEC, -DSCENARIO, -DOUT; programs run with argument vectors.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(tune_json file)   # the JSON written by `tune ARGN --json file`, without its wall times
  file(READ ${file} text)
  string(REGEX REPLACE "\"(seconds|total_training_s)\": [-+0-9.eE]+" "" text "${text}")
  set(json "${text}" PARENT_SCOPE)
endfunction()
set(common tune ${SCENARIO} --quiet)
execute_process(COMMAND ${SMCVERIFY} ${common} --budget 2 --threads 2 --json ${OUT}/threads.json RESULT_VARIABLE rc_threads
                OUTPUT_QUIET)
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 3 ${SMCVERIFY} ${common} --budget 2 --threads 1 --json ${OUT}/mpi.json
                RESULT_VARIABLE rc_mpi OUTPUT_QUIET)
execute_process(COMMAND ${SMCVERIFY} ${common} --budget 3 --threads 2 --json ${OUT}/budget3.json RESULT_VARIABLE rc_3
                OUTPUT_QUIET)
if(NOT rc_threads EQUAL 0 OR NOT rc_mpi EQUAL 0 OR NOT rc_3 EQUAL 0)
  message(FATAL_ERROR "exit codes: threads ${rc_threads}, mpirun ${rc_mpi}, budget 3 ${rc_3}")
endif()
tune_json(${OUT}/threads.json)
set(a "${json}")
tune_json(${OUT}/mpi.json)
if(NOT a STREQUAL json)
  message(FATAL_ERROR "tune's JSON differs between the threaded and the MPI run")
endif()
tune_json(${OUT}/budget3.json)
if(a STREQUAL json)
  message(FATAL_ERROR "the comparison does not see the budget: budget 2 and 3 give the same JSON")
endif()
message(STATUS "threaded and MPI tune agree (budget 2, 3 ranks); budget 3 differs as it must")
