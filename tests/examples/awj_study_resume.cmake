# SPDX-License-Identifier: MIT
# cmake -D EXE=<awj_jet> -D DIR=<scratch dir> -P awj_study_resume.cmake
# A paper study on a short column, kept runs and all; then the state a kill -9 after its 9th run
# leaves (9 finished run files, each written whole, and the half-written file of the 10th) in a
# fresh folder, run again with the same arguments: it takes the 9 runs, flies the other 9, and
# writes the uninterrupted study.csv (wall_s aside), then removes the runs. A rerun with another
# parameter over kept runs is refused with the field named.
set(args --study paper --column 1 --seeds 1 --jobs 2)
file(REMOVE_RECURSE ${DIR}/full ${DIR}/resumed)
execute_process(COMMAND ${EXE} ${args} --keep-runs --out ${DIR}/full RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the full study failed (${rc}): ${err}")
endif()
file(GLOB kept ${DIR}/full/runs/*.run)
list(LENGTH kept count)
if(NOT count EQUAL 18)
  message(FATAL_ERROR "the full study kept ${count} runs, not 18")
endif()
list(SORT kept)
list(SUBLIST kept 0 9 finished)
list(GET kept 9 in_flight)
file(MAKE_DIRECTORY ${DIR}/resumed/runs)
file(COPY ${finished} DESTINATION ${DIR}/resumed/runs)
get_filename_component(name ${in_flight} NAME)
file(READ ${in_flight} head LIMIT 200)
file(WRITE ${DIR}/resumed/runs/${name}.partial "${head}")
execute_process(COMMAND ${EXE} ${args} --out ${DIR}/resumed RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed study failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "study: 9 of 18 runs taken from")
  message(FATAL_ERROR "the resumed study did not take the 9 finished runs: ${out}")
endif()
foreach(which full resumed)
  file(STRINGS ${DIR}/${which}/study.csv rows)
  set(${which}_rows)
  foreach(row ${rows})
    string(REGEX REPLACE ",[^,]*$" "" row "${row}")  # wall_s, the last column
    list(APPEND ${which}_rows "${row}")
  endforeach()
endforeach()
if(NOT full_rows STREQUAL resumed_rows)
  message(FATAL_ERROR "the resumed study.csv differs from the uninterrupted one")
endif()
if(EXISTS ${DIR}/resumed/runs)
  message(FATAL_ERROR "the finished study left its runs in ${DIR}/resumed/runs (no --keep-runs)")
endif()
execute_process(COMMAND ${EXE} ${args} --mu-water 0.3 --out ${DIR}/full RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 2 OR NOT err MATCHES "water_friction=0.05")
  message(FATAL_ERROR "runs of other parameters were not refused by name (${rc}): ${err}")
endif()
message(STATUS "resumed from 9 of 18 runs to the same study.csv; other parameters refused: ${err}")
