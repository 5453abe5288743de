# SPDX-License-Identifier: MIT
# Every benchmarks/<name>.cpp and benchmarks/<sub>/<name>.cpp is the executable <name> (one
# main each). Names must be unique across subfolders. Configure with the `bench` preset
# (Release): timings from any other build type are not meaningful.
# Executables land in <build>/benchmarks/<name>. Catch2, when installed, is linked so a file
# may use BENCHMARK (define CATCH_CONFIG_MAIN and CATCH_CONFIG_ENABLE_BENCHMARKING itself).
# moreau::hdf5 is linked too when it exists (`cmake --preset bench -D MOREAU_ENABLE_HDF5=ON`).
file(GLOB moreau_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
if(NOT moreau_bench_sources)
  message(STATUS "moreau: no benchmarks yet (benchmarks/<name>.cpp, benchmarks/<sub>/<name>.cpp)")
  return()
endif()

get_property(_moreau_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT _moreau_multi_config AND NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "moreau: benchmarks built with CMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}; "
                  "use the Release `bench` preset (cmake --preset bench) for timings")
endif()

find_package(Catch2 2 QUIET)

# Siconos numerics (Debian: libsiconos-numerics-dev), for the comparison harness in
# benchmarks/siconos/ only: `cmake --preset bench -D MOREAU_ENABLE_HDF5=ON -D MOREAU_ENABLE_SICONOS=ON`.
# Never linked into the library, the tests or the other benchmarks.
if(MOREAU_ENABLE_SICONOS)
  find_path(MOREAU_SICONOS_INCLUDE_DIR siconos/numerics/NonSmoothDrivers.h)
  find_library(MOREAU_SICONOS_LIBRARY siconos_numerics)
  if(MOREAU_SICONOS_INCLUDE_DIR AND MOREAU_SICONOS_LIBRARY)
    add_library(moreau_siconos INTERFACE)
    target_include_directories(moreau_siconos SYSTEM INTERFACE ${MOREAU_SICONOS_INCLUDE_DIR}/siconos
                               ${MOREAU_SICONOS_INCLUDE_DIR}/siconos/numerics)
    target_link_libraries(moreau_siconos INTERFACE ${MOREAU_SICONOS_LIBRARY})
    target_compile_definitions(moreau_siconos INTERFACE MOREAU_HAS_SICONOS)
    message(STATUS "moreau: Siconos numerics found (${MOREAU_SICONOS_LIBRARY}): benchmarks/siconos/ enabled")
  else()
    message(WARNING "moreau: MOREAU_ENABLE_SICONOS=ON but Siconos numerics was not found "
                    "(install libsiconos-numerics-dev); benchmarks/siconos/ builds as a stub that says so")
  endif()
endif()

foreach(source ${moreau_bench_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name STREQUAL "bench_threads" AND NOT MOREAU_ENABLE_OPENMP)
    continue()  # 1 against 2 threads: needs OpenMP
  endif()
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  if(TARGET ${name})
    message(FATAL_ERROR "moreau: benchmark benchmarks/${rel} is named like an existing target '${name}'; rename it")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE moreau::moreau moreau_dev_flags)
  if(TARGET Catch2::Catch2)
    target_link_libraries(${name} PRIVATE Catch2::Catch2)
  endif()
  # HDF5 (FCLIB I/O) when configured with -D MOREAU_ENABLE_HDF5=ON: the file sees MOREAU_HAS_HDF5.
  if(TARGET moreau::hdf5)
    target_link_libraries(${name} PRIVATE moreau::hdf5)
  endif()
  if(rel MATCHES "^siconos/" AND TARGET moreau_siconos)
    target_link_libraries(${name} PRIVATE moreau_siconos)
  endif()
  # The shared folder beside the repository (FCLIB problems, scenes), and our own hard FCLIB
  # problems, for data-driven benchmarks.
  target_compile_definitions(${name} PRIVATE MOREAU_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                             MOREAU_HARD_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/benchmarks/fclib_problems")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
