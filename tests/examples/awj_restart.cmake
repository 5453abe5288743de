# SPDX-License-Identifier: MIT
# cmake -D EXE=<awj_jet> -D DIR=<scratch dir> -P awj_restart.cmake
# awj_jet on a short column writing a checkpoint every 300 flight steps, then awj_jet restarted
# from the last one in a new process: the two result lines agree (wall time left out).
set(args --column 1 --h 2 --seed 3)
set(file ${DIR}/awj_restart.ckpt)
file(REMOVE ${file})
execute_process(COMMAND ${EXE} ${args} --checkpoint-every 300 --checkpoint ${file} OUTPUT_VARIABLE first
                RESULT_VARIABLE rc_first ERROR_VARIABLE err_first TIMEOUT 300)
execute_process(COMMAND ${EXE} ${args} --restart ${file} OUTPUT_VARIABLE second RESULT_VARIABLE rc_second
                ERROR_VARIABLE err_second TIMEOUT 300)
if(NOT rc_first EQUAL 0 OR NOT rc_second EQUAL 0)
  message(FATAL_ERROR "a run failed: ${rc_first} ${err_first} / ${rc_second} ${err_second}")
endif()
string(REGEX MATCH "h_mm=[^\n]*" line_first "${first}")
string(REGEX MATCH "h_mm=[^\n]*" line_second "${second}")
string(REGEX REPLACE " wall_s=[0-9.]+" "" line_first "${line_first}")
string(REGEX REPLACE " wall_s=[0-9.]+" "" line_second "${line_second}")
message(STATUS "one run:   ${line_first}")
message(STATUS "restarted: ${line_second}")
if(line_first STREQUAL "" OR NOT line_first STREQUAL line_second)
  message(FATAL_ERROR "the restarted run's result line differs")
endif()
