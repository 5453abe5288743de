# SPDX-License-Identifier: MIT
# ctest COST of the longest Catch2 tests, read at test time after the discovered tests
# (tests/CMakeLists.txt adds it to TEST_INCLUDE_FILES after catch_discover_tests). A fresh CI
# machine has no timings, so ctest -j starts tests in decreasing COST; without these, every
# physics test has cost 10 and they start in file order: the polyhedral jet, one of the last,
# then ran alone at the end of the sanitized run (about 3 min with the other core idle).
# Costs are the seconds each took under the sanitizers (ctest --preset sanitize -j1, this VM,
# 2026-12-18; 348 s for all 160), plus 10 so that they stay above the other physics tests.
# The default AWJ scene runs in the release run only (41 s there, six seeds): 60.
# The fail and package tests (COST 100) still start first in the release run. A name that no
# longer exists is ignored by ctest; keep this list in step with renamed tests.
set_tests_properties("physics.polyhedral jet: grains in the sample, target impulse = sample momentum"
                     PROPERTIES COST 60)
set_tests_properties("physics.over-relaxed NLGS keeps every impulse in the Coulomb cone"
                     PROPERTIES COST 54)
set_tests_properties("physics.the jet's impulse on the target is its momentum at arrival, and falls with h as drag predicts"
                     PROPERTIES COST 53)
set_tests_properties("physics.Hertz-Mindlin and NSCD agree on a settled pile"
                     PROPERTIES COST 53)
set_tests_properties("physics.the AWJ model at h = 0 does not clog, and the target field VTK series lines up"
                     PROPERTIES COST 52)
set_tests_properties("physics.projected Jacobi reaches the Gauss-Seidel solution on a settled pile"
                     PROPERTIES COST 47)
set_tests_properties("physics.reported phase times are nested inside the measured wall time"
                     PROPERTIES COST 30)
set_tests_properties("physics.the industrial jet at 855 m/s stays on the right side of the target"
                     PROPERTIES COST 22)
set_tests_properties("physics.the AWJ run is reproducible from its seed"
                     PROPERTIES COST 22)
set_tests_properties("physics.default AWJ scene, 6 seeds: momentum, footprint band, fluid limit at h = 0"
                     PROPERTIES COST 60)
set_tests_properties("physics.abrasive raises the force on the target as the mixture density"
                     PROPERTIES COST 55)
