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
  if(TARGET moreau::mpi)  # studies over MPI ranks, when configured with -D MOREAU_ENABLE_MPI=ON
    target_link_libraries(${name} PRIVATE moreau::mpi)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The composed jet of the README builds and runs on a short column (tests/physics/jet/composed_jet.cpp
# checks its physics); the result line is its output.
if(MOREAU_BUILD_TESTS AND TARGET custom_jet)
  add_test(NAME example.custom_jet
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:custom_jet> "-D ARGS=--column;1.5;--h;3"
                   "-D EXPECT=force_n=[0-9.]+ .*momentum_balance=" -P ${PROJECT_SOURCE_DIR}/tests/examples/run_and_match.cmake)
endif()

# Under MPI the study's runs are spread over 2 ranks and rank 0 writes the study.csv of one process
# (tests/examples/mpi_study.cmake: the two files compared without their wall_s column).
if(MOREAU_BUILD_TESTS AND TARGET moreau::mpi AND TARGET awj_jet)
  add_test(NAME example.mpi_study
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:awj_jet> -D MPIEXEC=${MPIEXEC_EXECUTABLE}
                   -D DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_study -P ${PROJECT_SOURCE_DIR}/tests/examples/mpi_study.cmake)
  set_tests_properties(example.mpi_study PROPERTIES RUN_SERIAL TRUE)
endif()

# Every example refuses a malformed command line with exit code 2 and the flag or value named
# (tests/examples/bad_command_line.cmake; docs/bad_input.md).
if(MOREAU_BUILD_TESTS)
  function(moreau_bad_command_line name example expect)
    if(TARGET ${example})
      add_test(NAME example.bad_command_line.${name}
               COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${example}> "-D ARGS=${ARGN}" -D "EXPECT=${expect}"
                       -P ${PROJECT_SOURCE_DIR}/tests/examples/bad_command_line.cmake)
    endif()
  endfunction()
  moreau_bad_command_line(awj_jet_not_a_number awj_jet "--h: 'abc' is not a number" --h abc)
  moreau_bad_command_line(awj_jet_out_of_range awj_jet "--cv: 80 is outside the accepted range" --cv 80)
  moreau_bad_command_line(awj_jet_unknown awj_jet "unknown option '--speed'" --speed 3)
  moreau_bad_command_line(awj_jet_missing_value awj_jet "--seeds needs a value" --seeds)
  moreau_bad_command_line(awj_jet_bad_study awj_jet "'fast' is not a known study" --study fast)
  moreau_bad_command_line(polyhedral_abrasive_vertices polyhedral_abrasive "--vertices: 2 is outside" --vertices 2)
  moreau_bad_command_line(polyhedral_abrasive_unknown polyhedral_abrasive "unknown option '--grains'" --grains)
  moreau_bad_command_line(custom_jet_seeds custom_jet "--seeds: 0 is outside" --seeds 0)
  if(TARGET moreau::hdf5)  # without HDF5 fclib_solve only says so
    moreau_bad_command_line(fclib_solve_no_file fclib_solve "an FCLIB file is required")
  endif()
  moreau_bad_command_line(sphere_pile_not_a_number sphere_pile "beads must be a number" 12x)
  moreau_bad_command_line(sphere_pile_negative_steps sphere_pile "steps must be a whole number" 10 -5)
endif()

# A long jet run stopped and continued in a new process gives the same result line.
if(MOREAU_BUILD_TESTS AND TARGET awj_jet)
  add_test(NAME example.awj_jet_restart
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:awj_jet> -D DIR=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${PROJECT_SOURCE_DIR}/tests/examples/awj_restart.cmake)
  # A study killed half-way resumes from its finished runs to the same study.csv.
  add_test(NAME example.awj_study_resume
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:awj_jet> -D DIR=${CMAKE_CURRENT_BINARY_DIR}/study_resume
                   -P ${PROJECT_SOURCE_DIR}/tests/examples/awj_study_resume.cmake)
  set_tests_properties(example.awj_study_resume PROPERTIES COST 60)
endif()
