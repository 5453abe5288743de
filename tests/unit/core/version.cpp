// SPDX-License-Identifier: MIT
// <moreau/core/version.hpp> must agree with project(VERSION) in CMakeLists.txt; the build passes
// the CMake version in as MOREAU_CMAKE_PROJECT_VERSION* (tests/CMakeLists.txt).
#include <moreau/core/version.hpp>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("MOREAU_VERSION_STRING equals the CMake project version", "[core][version]") {
  CHECK(std::string(MOREAU_VERSION_STRING) == MOREAU_CMAKE_PROJECT_VERSION);
  CHECK(moreau::version_major == MOREAU_CMAKE_PROJECT_VERSION_MAJOR);
  CHECK(moreau::version_minor == MOREAU_CMAKE_PROJECT_VERSION_MINOR);
  CHECK(moreau::version_patch == MOREAU_CMAKE_PROJECT_VERSION_PATCH);
  CHECK(std::string(MOREAU_VERSION_STRING) == std::to_string(MOREAU_VERSION_MAJOR) + "." +
                                                  std::to_string(MOREAU_VERSION_MINOR) + "." +
                                                  std::to_string(MOREAU_VERSION_PATCH));
}
