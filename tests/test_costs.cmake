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
foreach(entry
    "polyhedral jet: grains in the sample, target impulse = sample momentum|60"
    "over-relaxed NLGS keeps every impulse in the Coulomb cone|54"
    "the AWJ model on a short column: momentum balance and a Gaussian footprint|53"
    "Hertz-Mindlin and NSCD agree on a settled pile|53"
    "the AWJ model at h = 0 does not clog, and the target field VTK series lines up|52"
    "projected Jacobi reaches the Gauss-Seidel solution on a settled pile|47"
    "reported phase times add up to the measured wall time|30"
    "the industrial jet at 855 m/s stays on the right side of the target|22"
    "the AWJ run is reproducible from its seed|22"
    "default AWJ scene, 6 seeds: mean momentum balance and force within 5 percent|60")
  string(FIND "${entry}" "|" bar REVERSE)
  string(SUBSTRING "${entry}" 0 ${bar} name)
  math(EXPR value_start "${bar} + 1")
  string(SUBSTRING "${entry}" ${value_start} -1 cost)
  set_tests_properties("physics.${name}" PROPERTIES COST ${cost})
endforeach()
