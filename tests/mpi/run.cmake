# mpi_campaign_matches_threads: `mpirun --oversubscribe -n 3 smcverify verify` writes
# the same runs.jsonl and summary.json as the threaded run of the same seed; a campaign cut short (the
# lines of a rank that died lost) and continued with --resume under MPI ends the same too.
# -DSMCVERIFY, -DMPIEXEC, -DSCENARIO, -DOUT. Programs run with argument vectors (execute_process).
file(REMOVE_RECURSE ${OUT})
set(common verify ${SCENARIO} --runs 12 --quiet)
execute_process(COMMAND ${SMCVERIFY} ${common} --threads 2 --out ${OUT}/threads RESULT_VARIABLE rc_threads)
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 3 ${SMCVERIFY} ${common} --threads 1 --out ${OUT}/mpi
                RESULT_VARIABLE rc_mpi)
if(NOT rc_threads EQUAL 0 OR NOT rc_mpi EQUAL 0)
  message(FATAL_ERROR "exit codes: threads ${rc_threads}, mpirun ${rc_mpi}")
endif()
foreach(f runs.jsonl summary.json)
  file(READ ${OUT}/threads/${f} a)
  file(READ ${OUT}/mpi/${f} b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} differs between the threaded and the MPI campaign")
  endif()
endforeach()
# Cut the MPI campaign to its first 5 runs and continue it under MPI.
file(STRINGS ${OUT}/mpi/runs.jsonl lines)
list(SUBLIST lines 0 5 kept)
list(JOIN kept "\n" text)
file(WRITE ${OUT}/mpi/runs.jsonl "${text}\n")
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 3 ${SMCVERIFY} ${common} --threads 1 --out ${OUT}/mpi --resume
                RESULT_VARIABLE rc_resume)
if(NOT rc_resume EQUAL 0)
  message(FATAL_ERROR "mpirun --resume: exit ${rc_resume}")
endif()
foreach(f runs.jsonl summary.json)
  file(READ ${OUT}/threads/${f} a)
  file(READ ${OUT}/mpi/${f} b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} differs after the resumed MPI campaign")
  endif()
endforeach()
# A subcommand that does not distribute is refused on every rank (exit 2 via MPI_Abort).
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 2 ${SMCVERIFY} bounds ${SCENARIO} RESULT_VARIABLE rc_bounds
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc_bounds EQUAL 0 OR NOT err MATCHES "only `smcverify verify` and `smcverify tune` distribute")
  message(FATAL_ERROR "bounds under mpirun: exit ${rc_bounds}: ${err}")
endif()
message(STATUS "threaded and MPI campaigns agree (12 runs, 3 ranks), also after --resume")
