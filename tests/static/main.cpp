// SPDX-License-Identifier: MIT
// moreau_static_tests: every other file in tests/static/ is static_asserts, so compiling this
// binary is the test; running it (ctest static.compile) only confirms that it was built.
int main() { return 0; }
