# SPDX-License-Identifier: MIT
# One binary per test folder (STYLE.md §5.8):
#   unit/     Catch2, mirrors include/           → moreau_unit_tests     (ctest: unit.<case>)
#   physics/  Catch2, analytic & convergence     → moreau_physics_tests  (ctest: physics.<case>)
#   golden/   Catch2, state hashes vs committed   → moreau_golden_tests   (ctest: golden.<case>)
#   io/       Catch2, FCLIB/HDF5 (moreau::hdf5)  → moreau_io_tests       (ctest: io.<case>)
#   static/   static_assert only; the build is the test → moreau_static_tests (ctest: static.compile)
#   fail/     must-not-compile, message pinned by regex  (ctest: fail.<name>, see fail/CMakeLists.txt)
#   package/  consumer project, installed and as a subdirectory (ctest: package.*)
# New .cpp files are picked up at the next build (CONFIGURE_DEPENDS); no list to edit.
find_package(Catch2 2 REQUIRED)
include(Catch)

# What every test translation unit gets: the library, our warnings, and the checks that the
# Release preset would otherwise compile out (assertions stay on in tested code).
add_library(moreau_test_settings INTERFACE)
target_link_libraries(moreau_test_settings INTERFACE moreau::moreau moreau_dev_flags)
target_compile_definitions(
  moreau_test_settings
  INTERFACE MOREAU_ENABLE_VALIDATE MOREAU_ENABLE_ASSERT
            # So a test can check that include/moreau/core/version.hpp agrees with project().
            MOREAU_CMAKE_PROJECT_VERSION="${PROJECT_VERSION}"
            MOREAU_CMAKE_PROJECT_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
            MOREAU_CMAKE_PROJECT_VERSION_MINOR=${PROJECT_VERSION_MINOR}
            MOREAU_CMAKE_PROJECT_VERSION_PATCH=${PROJECT_VERSION_PATCH})

# Test files per unity translation unit (0: one unit per binary, 1: no unity build).
set(MOREAU_TEST_UNITY_BATCH 8 CACHE STRING "test .cpp files compiled together in one unity translation unit")

# Catch2's main, compiled once and linked into each Catch2 binary.
add_library(moreau_catch_main OBJECT catch_main.cpp)
target_link_libraries(moreau_catch_main PUBLIC Catch2::Catch2 PRIVATE moreau_dev_flags)

# moreau_add_catch_binary(<folder> <target> <ctest prefix> <cost>): all .cpp under <folder>, with
# Catch2's main from moreau_catch_main. Skipped while the folder holds no .cpp.
# <cost> is the ctest COST of each of its tests: with no timings yet (a fresh CI machine) ctest -j
# starts the costlier tests first, so the long physics runs start early and the short unit tests
# fill the other core at the end instead of one long run finishing alone.
function(moreau_add_catch_binary folder target prefix cost)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    message(STATUS "moreau: tests/${folder}/ has no test files yet, ${target} not built")
    return()
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE moreau_test_settings moreau_catch_main Catch2::Catch2)
  # Unity batches: each test file alone spends most of its compile time on what they all
  # share (Catch2, Eigen, the world's instantiations). Under the sanitizers 4 physics files
  # took 236 s of CPU one by one and 60 s as one unit.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${MOREAU_TEST_UNITY_BATCH})
  # A name CTest cannot pass back to Catch (a ';' splits it) would match no case and "pass".
  catch_discover_tests(${target} TEST_PREFIX "${prefix}" PROPERTIES COST ${cost} FAIL_REGULAR_EXPRESSION
                       "No test cases matched" ${ARGN})
endfunction()

moreau_add_catch_binary(unit moreau_unit_tests "unit." 1)
moreau_add_catch_binary(physics moreau_physics_tests "physics." 10)
# golden/: bit-identity guard (state hashes against committed values), Release builds only: the
# sanitize preset neither builds nor runs it (its tests are unit.* and physics.*).
# Golden values are bits of the non-FMA rounding: a build whose flags fuse multiply-adds (the
# `native` preset) gets one disabled test that says so instead of hashes that cannot match.
include(CheckCXXSourceCompiles)
string(TOUPPER "${CMAKE_BUILD_TYPE}" moreau_build_type)
set(CMAKE_REQUIRED_FLAGS "${CMAKE_CXX_FLAGS_${moreau_build_type}}")
check_cxx_source_compiles("#ifdef __FMA__\n#error fma\n#endif\nint main() { return 0; }" MOREAU_BUILD_WITHOUT_FMA)
unset(CMAKE_REQUIRED_FLAGS)
if(MOREAU_BUILD_WITHOUT_FMA)
  moreau_add_catch_binary(golden moreau_golden_tests "golden." 60)
else()
  add_test(NAME golden.not_applicable COMMAND ${CMAKE_COMMAND} -E echo "golden values need a build without FMA")
  set_tests_properties(golden.not_applicable PROPERTIES DISABLED TRUE)
  message(STATUS "moreau: this build fuses multiply-adds: golden values do not apply, golden.not_applicable is disabled")
endif()
# The same numbers on any number of threads: only an OpenMP build has threads to compare.
if(MOREAU_ENABLE_OPENMP)
  # One at a time, the threads yielding when idle: each case runs up to 3 threads on this 2-core
  # machine, and two cases side by side with spinning threads ran several times slower.
  moreau_add_catch_binary(threads moreau_thread_tests "threads." 10 RUN_SERIAL TRUE ENVIRONMENT OMP_WAIT_POLICY=passive)
endif()
# restart/: checkpoint, then restart in a new process, against one run (io/checkpoint.hpp).
add_executable(moreau_restart_run restart/restart_run.cpp)
target_link_libraries(moreau_restart_run PRIVATE moreau_test_settings)
foreach(scene_steps spheres:120:60 frictionless:120:60 mixed:120:60 hertz:600:300)
  string(REPLACE ":" ";" parts ${scene_steps})
  list(GET parts 0 scene)
  list(GET parts 1 steps)
  list(GET parts 2 split)
  add_test(NAME restart.${scene}
           COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:moreau_restart_run> -D SCENE=${scene} -D STEPS=${steps}
                   -D SPLIT=${split} -D DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/restart/run_restart.cmake)
endforeach()
# The longest physics tests get a COST of their own (measured seconds): read by ctest after the
# discovered tests above, since the discovery writes their names only at build time.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)

# Both Catch2 binaries as one goal (the sanitize build preset): make then compiles their units
# side by side, where two goals on the command line are built one after the other.
add_custom_target(moreau_catch_tests)
add_dependencies(moreau_catch_tests moreau_unit_tests moreau_physics_tests)

# io/: FCLIB files through HDF5, only when moreau::hdf5 exists (-D MOREAU_ENABLE_HDF5=ON, the
# `hdf5` preset). The FCLIB test problems live in the shared folder beside the repository.
if(TARGET moreau::hdf5)
  moreau_add_catch_binary(io moreau_io_tests "io." 1)
  if(TARGET moreau_io_tests)
    target_link_libraries(moreau_io_tests PRIVATE moreau::hdf5)
    target_compile_definitions(moreau_io_tests PRIVATE MOREAU_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                                     MOREAU_HARD_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/benchmarks/fclib_problems")
  endif()
else()
  message(STATUS "moreau: HDF5 not enabled or not found, tests/io/ (moreau_io_tests) not built")
endif()

# Compile-only checks: every .cpp under static/ is static_asserts; main.cpp makes it a program.
file(GLOB_RECURSE moreau_static_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp)
add_executable(moreau_static_tests ${moreau_static_sources})
target_link_libraries(moreau_static_tests PRIVATE moreau_test_settings)
add_test(NAME static.compile COMMAND moreau_static_tests)
# The include graph: no cycle, the layering of DESIGN.md §6 (a CMake script, no build needed).
add_test(NAME static.include_graph COMMAND ${CMAKE_COMMAND} -D ROOT=${PROJECT_SOURCE_DIR}/include -P
                                           ${CMAKE_CURRENT_SOURCE_DIR}/static/include_graph.cmake)

# Self-contained files (`cmake --build --preset self-contained`, run by .ci/run): every public
# header compiled alone in a translation unit of its own, and every test file without its unity
# batch, so a file that compiles only because a neighbour included what it uses fails. Only the
# front end is the check: -fsyntax-only parses and instantiates every template but writes no
# object (nothing links these), at half the time of -O0. Not part of `all`.
file(GLOB_RECURSE moreau_public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/moreau/*.hpp)
set(moreau_header_units)
foreach(header ${moreau_public_headers})
  if((header STREQUAL "moreau/io/fclib.hpp" AND NOT TARGET moreau::hdf5)
     OR (header STREQUAL "moreau/jet/study_mpi.hpp" AND NOT TARGET moreau::mpi))
    continue()  # needs an optional dependency this build does not have
  endif()
  string(REPLACE "/" "__" unit ${header})
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/self_contained/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include <${header}>\n#include <${header}>  // twice: the guard holds\n")
  list(APPEND moreau_header_units ${unit})
endforeach()
file(GLOB_RECURSE moreau_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/threads/*.cpp)
if(NOT MOREAU_BUILD_WITHOUT_FMA)
  list(FILTER moreau_test_sources EXCLUDE REGEX "/golden/")
endif()
if(TARGET moreau::hdf5)
  file(GLOB moreau_io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
  list(APPEND moreau_test_sources ${moreau_io_test_sources})
endif()
add_library(moreau_self_contained OBJECT EXCLUDE_FROM_ALL ${moreau_header_units} ${moreau_test_sources})
target_link_libraries(moreau_self_contained PRIVATE moreau_test_settings Catch2::Catch2)
foreach(optional moreau::hdf5 moreau::mpi)
  if(TARGET ${optional})
    target_link_libraries(moreau_self_contained PRIVATE ${optional})
  endif()
endforeach()
target_compile_options(moreau_self_contained PRIVATE -fsyntax-only)
set_target_properties(moreau_self_contained PROPERTIES UNITY_BUILD OFF)

# Must-not-compile tests.
add_subdirectory(fail)

# The library as a consumer sees it: `cmake --install` + find_package, and add_subdirectory.
foreach(mode find_package add_subdirectory)
  add_test(NAME package.${mode}
           COMMAND ${CMAKE_COMMAND} -D MODE=${mode} -D MOREAU_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -D MOREAU_BINARY_DIR=${PROJECT_BINARY_DIR} -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package/${mode}
                   -D CONFIG=$<CONFIG> "-D GENERATOR=${CMAKE_GENERATOR}" -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -D EXPECTED_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  # It configures and builds a project: one build at a time (shared with the fail tests).
  set_tests_properties(package.${mode} PROPERTIES RESOURCE_LOCK build LABELS package COST 100)
endforeach()

# The determinism test compares bits: no fused multiply-add contraction there (STYLE.md §5.8).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/physics/stability/long_run.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off
                                                                                    SKIP_UNITY_BUILD_INCLUSION ON)
