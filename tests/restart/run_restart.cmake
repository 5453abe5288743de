# SPDX-License-Identifier: MIT
# cmake -D EXE=<restart_run> -D SCENE=<name> -D STEPS=N -D SPLIT=K -D DIR=<scratch dir> -P run_restart.cmake
# Runs N steps in one process, then K steps + checkpoint and a restart with N − K steps in two
# more processes; passes when the two final state hashes are the same.
math(EXPR rest "${STEPS} - ${SPLIT}")
set(file ${DIR}/${SCENE}.checkpoint)
execute_process(COMMAND ${EXE} ${SCENE} full ${STEPS} OUTPUT_VARIABLE full RESULT_VARIABLE rc_full)
execute_process(COMMAND ${EXE} ${SCENE} first ${SPLIT} ${file} RESULT_VARIABLE rc_first ERROR_VARIABLE err_first)
execute_process(COMMAND ${EXE} ${SCENE} second ${file} ${rest} OUTPUT_VARIABLE second RESULT_VARIABLE rc_second
                ERROR_VARIABLE err_second)
if(NOT rc_full EQUAL 0 OR NOT rc_first EQUAL 0 OR NOT rc_second EQUAL 0)
  message(FATAL_ERROR "a run failed: full ${rc_full}, first ${rc_first} ${err_first}, second ${rc_second} ${err_second}")
endif()
message(STATUS "one run:   ${full}")
message(STATUS "restarted: ${second}")
if(NOT full STREQUAL second)
  message(FATAL_ERROR "the restarted run differs from the run in one process")
endif()
