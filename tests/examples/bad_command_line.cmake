# SPDX-License-Identifier: MIT
# cmake -D EXE=<example> -D ARGS="<args;...>" -D EXPECT=<regex> -P bad_command_line.cmake
# Runs an example with a malformed command line: passes when it exits with code 2 and its
# error output matches EXPECT (the flag or value named), within 60 s (no hang).
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit code ${rc}, not 2: ${err}${out}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the message does not match '${EXPECT}': ${err}")
endif()
message(STATUS "refused as expected: ${err}")
