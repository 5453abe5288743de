# SPDX-License-Identifier: MIT
# Must-not-compile tests, after Eigen's failtest (STYLE.md §5.8). Each case is one file
# tests/fail/<name>.cpp that misuses the library; its target fail_<name> is left out of ALL and
# the CTest case fail.<name> builds it. The case passes only when
#   1. the build fails, and
#   2. the build output matches <regex> (our static_assert sentence).
# A case that compiles, or that breaks for an unrelated reason (a typo, a missing include),
# fails. Compiler output is taken with LC_ALL=C so quotes are plain ASCII.
#
# <regex> is a CMake regular expression matched against the whole build log; escape regex
# characters of the message ("moreau::shape_set<\\.\\.\\.>", "\\(got"). It may contain ';'.
# The cases build one at a time (RESOURCE_LOCK build), not in parallel with each other or with
# the package tests.

function(moreau_add_fail_test name regex)
  set(target fail_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  # Only the library and the test macros: no -Werror, so a warning cannot mask the message.
  target_link_libraries(${target} PRIVATE moreau::moreau)
  target_compile_definitions(${target} PRIVATE MOREAU_ENABLE_VALIDATE MOREAU_ENABLE_ASSERT)
  set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE EXCLUDE_FROM_DEFAULT_BUILD TRUE)

  # The regex goes through a file, so any character (';' included) reaches the check intact.
  set(regex_file ${CMAKE_CURRENT_BINARY_DIR}/${target}.regex)
  file(WRITE ${regex_file} "${regex}")
  add_test(NAME fail.${name}
           COMMAND ${CMAKE_COMMAND} -D BUILD_DIR=${CMAKE_BINARY_DIR} -D TARGET=${target} -D CONFIG=$<CONFIG>
                   -D REGEX_FILE=${regex_file} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fail_test.cmake)
  # One build at a time (the lock), so they form a serial chain of about 2 min: the highest COST
  # makes a fresh ctest -j start the chain first, beside the other tests, not alone at the end.
  set_tests_properties(fail.${name} PROPERTIES RESOURCE_LOCK build LABELS fail COST 100)
endfunction()

# ---------------------------------------------------------------------------------------------
# The cases: one line each, moreau_add_fail_test(<file name without .cpp> "<regex>").
# Group them by the header whose static_assert they pin.
# ---------------------------------------------------------------------------------------------

# scene/concepts.hpp: one sentence per slot and per cross-policy rule.
moreau_add_fail_test(config_bad_contact_law "moreau::world: Config::contact_law must model moreau::ContactLaw")
moreau_add_fail_test(config_bad_shape "Config::shapes must model moreau::Shape.*(support|has_support_map)")
moreau_add_fail_test(config_bad_drag "moreau::world: Config::drag must model moreau::DragModel; use moreau::drag::none")
moreau_add_fail_test(config_friction_without_rotation "a law with friction needs rotating bodies .spheres roll.")
moreau_add_fail_test(config_compliant_with_moreau_jean "an event-capturing integrator .moreau_jean. needs a non-smooth contact law")
moreau_add_fail_test(config_nonsmooth_with_explicit "an explicit integrator .symplectic_euler, velocity_verlet. needs a compliant contact law")
moreau_add_fail_test(config_polyhedra_without_rotation "moreau::world: non-spherical shapes must rotate; use moreau::rigid_body")

# scene/world.hpp: what a world with polyhedra accepts.
moreau_add_fail_test(config_polyhedra_compliant "moreau::world: scenes with polyhedra run with integrators::moreau_jean and a non-smooth law")
moreau_add_fail_test(config_polyhedra_jacobi "moreau::world: scenes with polyhedra are solved by solvers::nonlinear_gauss_seidel")
