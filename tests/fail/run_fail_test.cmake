# SPDX-License-Identifier: MIT
# cmake -D BUILD_DIR=... -D TARGET=fail_<name> -D CONFIG=<cfg> -D REGEX_FILE=... -P run_fail_test.cmake
# Builds TARGET, which must not compile, and checks the build log against the pinned message.
foreach(var BUILD_DIR TARGET REGEX_FILE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fail_test.cmake: -D ${var}=... is required")
  endif()
endforeach()
file(READ ${REGEX_FILE} regex)

set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C LANG=C
                        ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET} ${config_args}
                RESULT_VARIABLE result OUTPUT_VARIABLE log ERROR_VARIABLE log)

# The log goes out verbatim (message() without a mode does not re-wrap lines), the verdict last.
if(result EQUAL 0)
  message("${log}")
  message(FATAL_ERROR "${TARGET} compiled, but it must not")
endif()
if(NOT log MATCHES "${regex}")
  message("--- build output of ${TARGET} ---\n${log}--- end of build output ---")
  message(FATAL_ERROR "${TARGET} failed to compile, but not with the pinned message.\n"
                      "regex: ${regex}")
endif()
message(STATUS "${TARGET} failed to compile with the pinned message: ${CMAKE_MATCH_0}")
