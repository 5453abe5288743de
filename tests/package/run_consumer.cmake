# SPDX-License-Identifier: MIT
# cmake -D MODE=find_package|add_subdirectory -D MOREAU_SOURCE_DIR=... -D MOREAU_BINARY_DIR=...
#       -D WORK_DIR=... [-D CONFIG=...] [-D GENERATOR=...] [-D CXX_COMPILER=...] [-D EXPECTED_VERSION=...]
#       -P run_consumer.cmake
# find_package:     installs MOREAU_BINARY_DIR into WORK_DIR/prefix, then builds the consumer
#                   against that prefix only.
# add_subdirectory: builds the consumer with the source tree as a subdirectory.
# Then runs the consumer and checks it prints "moreau <EXPECTED_VERSION>". Works offline.
foreach(var MODE MOREAU_SOURCE_DIR MOREAU_BINARY_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D ${var}=... is required")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "package.${MODE}: ${step} failed (${result})\n  command: ${ARGN}\n${out}")
  endif()
  message(STATUS "package.${MODE}: ${step} ok")
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(config_args)
set(build_type_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
  set(build_type_args -D CMAKE_BUILD_TYPE=${CONFIG})
endif()
set(generator_args)
if(GENERATOR)
  set(generator_args -G ${GENERATOR})
endif()
set(compiler_args)
if(CXX_COMPILER)
  set(compiler_args -D CMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()

if(MODE STREQUAL "find_package")
  run("install" ${CMAKE_COMMAND} --install ${MOREAU_BINARY_DIR} --prefix ${prefix} ${config_args})
  foreach(file include/moreau/core.hpp share/cmake/moreau/moreauConfig.cmake
               share/cmake/moreau/moreauConfigVersion.cmake share/cmake/moreau/moreauTargets.cmake)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "package.${MODE}: ${file} was not installed into ${prefix}")
    endif()
  endforeach()
  # Only the fresh prefix: a moreau in the user's package registry must not satisfy the test.
  set(mode_args -D MOREAU_CONSUMER_MODE=find_package -D CMAKE_PREFIX_PATH=${prefix}
                -D CMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
elseif(MODE STREQUAL "add_subdirectory")
  set(mode_args -D MOREAU_CONSUMER_MODE=add_subdirectory -D MOREAU_SOURCE_DIR=${MOREAU_SOURCE_DIR})
else()
  message(FATAL_ERROR "run_consumer.cmake: MODE must be find_package or add_subdirectory, not '${MODE}'")
endif()

run("configure" ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${build} ${generator_args} ${compiler_args}
    ${build_type_args} ${mode_args})
if(MODE STREQUAL "find_package")
  # The consumer must have found the installed copy, not the source tree.
  file(STRINGS ${build}/CMakeCache.txt moreau_dir REGEX "^moreau_DIR:")
  string(FIND "${moreau_dir}" "${prefix}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "package.${MODE}: moreau was found outside the install prefix: ${moreau_dir}")
  endif()
endif()
run("build" ${CMAKE_COMMAND} --build ${build} ${config_args})

find_program(consumer moreau_consumer PATHS ${build} ${build}/${CONFIG} NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "package.${MODE}: the consumer executable was not found under ${build}")
endif()
run("run" ${consumer})
message(STATUS "package.${MODE}: consumer says:\n${out}")
if(EXPECTED_VERSION AND NOT out MATCHES "moreau ${EXPECTED_VERSION}\n")
  message(FATAL_ERROR "package.${MODE}: the consumer did not print 'moreau ${EXPECTED_VERSION}'")
endif()
if(NOT out MATCHES "caught moreau::error: moreau_consumer::main: radius must be finite and > 0 \\(got -1\\)")
  message(FATAL_ERROR "package.${MODE}: the consumer did not catch the expected moreau::error")
endif()
