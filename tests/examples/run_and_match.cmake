# SPDX-License-Identifier: MIT
# cmake -D EXE=<example> -D ARGS="<args;...>" -D EXPECT=<regex> -P run_and_match.cmake
# Runs an example: passes when it exits with code 0 and its standard output matches EXPECT
# (CTest's PASS_REGULAR_EXPRESSION alone ignores the exit code: a crash after the line would pass).
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}, not 0: ${err}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}'")
endif()
