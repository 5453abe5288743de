# SPDX-License-Identifier: MIT
# cmake -D EXE=<awj_jet> -D DIR=<scratch dir> -P awj_restart.cmake
# awj_jet on a short column writing a checkpoint every 300 flight steps, then awj_jet restarted
# from the last one in a new process: the two result lines agree (wall time left out), and the
# restarted process flew only the steps after that checkpoint.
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
# The same line from a program that ignored --restart and flew from launch would prove nothing:
# the restarted process must have taken only the steps after the last checkpoint.
foreach(run first second)
  if(NOT "${${run}}" MATCHES "flight steps: ([0-9]+) in all, ([0-9]+) in this process, resumed from step ([0-9]+)")
    message(FATAL_ERROR "the ${run} run printed no 'flight steps:' line")
  endif()
  set(${run}_all ${CMAKE_MATCH_1})
  set(${run}_here ${CMAKE_MATCH_2})
  set(${run}_from ${CMAKE_MATCH_3})
endforeach()
message(STATUS "steps: one run ${first_here} of ${first_all}; restarted ${second_here} from step ${second_from}")
math(EXPR last_checkpoint "${first_all} / 300 * 300")
math(EXPR rest "${first_all} - ${last_checkpoint}")
if(NOT first_here EQUAL first_all OR NOT first_from EQUAL 0)
  message(FATAL_ERROR "the first run did not fly every step itself: ${first_here} of ${first_all} from ${first_from}")
endif()
if(last_checkpoint EQUAL 0 OR NOT second_from EQUAL last_checkpoint OR NOT second_here EQUAL rest
   OR NOT second_all EQUAL first_all)
  message(FATAL_ERROR "the restart did not continue from the last checkpoint (step ${last_checkpoint}): "
                      "${second_here} steps from step ${second_from}, ${second_all} in all")
endif()
