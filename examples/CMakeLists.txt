# SPDX-License-Identifier: MIT
# Every folder examples/<name>/ with a main.cpp is the executable <name>, built from all .cpp
# files in that folder (tools/demo.sh runs one: DEMO=<name> bash tools/demo.sh).
# Executables land in <build>/examples/<name>.
file(GLOB moreau_example_mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
if(NOT moreau_example_mains)
  message(STATUS "moreau: no examples yet (examples/<name>/main.cpp)")
  return()
endif()

foreach(main ${moreau_example_mains})
  get_filename_component(dir ${main} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  if(TARGET ${name})
    message(FATAL_ERROR "moreau: example '${name}' clashes with an existing target of that name; rename examples/${name}/")
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE moreau::moreau moreau_dev_flags)
  if(TARGET moreau::hdf5)  # FCLIB I/O, when configured with -D MOREAU_ENABLE_HDF5=ON
    target_link_libraries(${name} PRIVATE moreau::hdf5)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The composed jet of the README builds and runs on a short column (tests/physics/jet/composed_jet.cpp
# checks its physics); the result line is its output.
if(MOREAU_BUILD_TESTS AND TARGET custom_jet)
  add_test(NAME example.custom_jet COMMAND custom_jet --column 1.5 --h 3)
  set_tests_properties(example.custom_jet PROPERTIES PASS_REGULAR_EXPRESSION "force_n=[0-9.]+ .*momentum_balance=")
endif()
