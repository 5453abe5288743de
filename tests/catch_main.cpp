// SPDX-License-Identifier: MIT
// Catch2's main and runner, compiled once for every Catch2 test binary (moreau_catch_main in
// tests/CMakeLists.txt): the heaviest file of the tests, 70 s under the sanitizers here.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
