# SPDX-License-Identifier: MIT
# A project that uses Moreau the way a user would (mp-units' test_package). Two modes:
#   -D MOREAU_CONSUMER_MODE=find_package      -D CMAKE_PREFIX_PATH=<install prefix>
#   -D MOREAU_CONSUMER_MODE=add_subdirectory  -D MOREAU_SOURCE_DIR=<moreau checkout>
# tests/package/run_consumer.cmake drives both (ctest: package.find_package, package.add_subdirectory).
cmake_minimum_required(VERSION 3.25)
project(moreau_consumer LANGUAGES CXX)

set(MOREAU_CONSUMER_MODE find_package CACHE STRING "How to get Moreau: find_package or add_subdirectory")
set_property(CACHE MOREAU_CONSUMER_MODE PROPERTY STRINGS find_package add_subdirectory)

if(MOREAU_CONSUMER_MODE STREQUAL "find_package")
  find_package(moreau 0.1 CONFIG REQUIRED)
elseif(MOREAU_CONSUMER_MODE STREQUAL "add_subdirectory")
  if(NOT IS_DIRECTORY "${MOREAU_SOURCE_DIR}")
    message(FATAL_ERROR "add_subdirectory mode needs -D MOREAU_SOURCE_DIR=<moreau checkout>")
  endif()
  add_subdirectory(${MOREAU_SOURCE_DIR} ${CMAKE_BINARY_DIR}/moreau)
  # As a subproject Moreau must bring the library only: no tests, examples or dev flags.
  foreach(dev_target moreau_dev_flags moreau_test_settings moreau_unit_tests moreau_static_tests)
    if(TARGET ${dev_target})
      message(FATAL_ERROR "moreau as a subproject defined its development target ${dev_target}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "MOREAU_CONSUMER_MODE must be find_package or add_subdirectory, not '${MOREAU_CONSUMER_MODE}'")
endif()

if(NOT TARGET moreau::moreau)
  message(FATAL_ERROR "moreau::moreau is not defined in ${MOREAU_CONSUMER_MODE} mode")
endif()

add_executable(moreau_consumer main.cpp)
target_link_libraries(moreau_consumer PRIVATE moreau::moreau)
