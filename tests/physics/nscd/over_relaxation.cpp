// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "pile_support.hpp"

using namespace moreau;

// Over-relaxed Gauss–Seidel (ω = 1.6) is projected SOR: every impulse it leaves lies in the
// Coulomb cone (p_n ≥ 0, ‖p_T‖ ≤ μ p_n) at every step of a pile settling from a lattice, where
// the plain blend ω p_new + (1−ω) p_old gives a contact taking off −0.6 p_old, an attraction.
// It also reaches the same floor reaction as ω = 1 on the settled pile (= the weight).
TEST_CASE("over-relaxed NLGS keeps every impulse in the Coulomb cone", "[nscd][solvers]") {
  const double mu = 0.4;
  world<test::nlgs_config> w{{.contact_law = {.friction = mu},
                             .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500, .relaxation = 1.6}}};
  const auto floor = test::build_pile(w, 300);
  double worst_normal = 0, worst_cone = 0, largest = 0;
  std::size_t loaded = 0;
  for (int k = 0; k < 1000; ++k) {
    w.step(5e-4);
    for (const auto& c : w.contacts()) {
      const double pn = c.impulse[0], pt = std::hypot(c.impulse[1], c.impulse[2]);
      worst_normal = std::min(worst_normal, pn);
      worst_cone = std::max(worst_cone, pt - mu * pn);
      loaded += pn > 0;
      largest = std::max(largest, pn);
    }
  }
  CHECK(loaded > 100000);
  CHECK(worst_normal >= 0.0);
  CAPTURE(worst_cone, largest);
  CHECK(worst_cone <= 1e-12 * largest);
  w.parameters().solver.tolerance = 1e-4;
  w.parameters().solver.max_checks = 2000;
  const auto& report = w.step(5e-4);
  REQUIRE(report.solver.converged);
  CAPTURE(w.kinetic_energy(), report.solver.iterations);
  CHECK(w.wall_reaction(floor).z() == Approx(test::total_mass(w) * test::g).epsilon(2e-3));

  // ω is used: the same pile with ω = 1 takes another path within 50 steps.
  const auto path = [](double omega) {
    world<test::nlgs_config> v{{.contact_law = {.friction = 0.4},
                               .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500, .relaxation = omega}}};
    test::build_pile(v, 300);
    for (int k = 0; k < 50; ++k) v.step(5e-4);
    return v.bodies().position;
  };
  CHECK(path(1.6) != path(1.0));
  CHECK(path(1.6) == path(1.6));
}
