// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "pile_support.hpp"

using namespace moreau;

namespace {
struct jacobi_config : defaults<double> {
  using solver = solvers::projected_jacobi<solvers::criteria::natural_map>;
};
}  // namespace

// Projected Jacobi solves the same one-step problem as Gauss–Seidel on a settled pile: from a
// cold start (ω = 0.5) it reaches a natural-map error of 1e-5 — in 11 200 sweeps where warm
// Gauss–Seidel needs 1 (release build), 29 700 where it needs 1 351 (native build: FMA rounding
// leaves a pile that still creeps under the quench; 2026-12-25), hence a cap of 2e5 — and its
// floor reaction agrees with Gauss–Seidel's (= the weight) within 1 %: the slowest Jacobi mode
// is the compression of the whole column.
TEST_CASE("projected Jacobi reaches the Gauss-Seidel solution on a settled pile", "[nscd][solvers]") {
  world<test::nlgs_config> gs{{.contact_law = {.friction = 0.4},
                              .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500}}};
  const auto floor = test::build_pile(gs, 300);
  for (int k = 0; k < 500; ++k) gs.step(5e-4);
  // Then quenched steps (each ends at rest): after 500 steps a pile may still be sliding in one
  // rounding and not in another; after these it holds by itself in any.
  for (int k = 0; k < 100; ++k) {
    gs.step(5e-4);
    for (auto& v : gs.bodies().velocity) v.setZero();
    for (auto& v : gs.bodies().angular_velocity) v.setZero();
    gs.bodies_changed();
  }
  world<jacobi_config> jacobi{{.contact_law = {.friction = 0.4},
                               .solver = {.tolerance = 1e-5, .sweeps_per_check = 50, .max_checks = 4000, .relaxation = 0.5}}};
  const auto jfloor = test::build_pile(jacobi, 300);
  for (std::size_t i = 0; i < gs.body_count(); ++i) {
    jacobi.bodies().position[i] = gs.bodies().position[i];
    jacobi.bodies().velocity[i] = gs.bodies().velocity[i];
    jacobi.bodies().angular_velocity[i] = gs.bodies().angular_velocity[i];
  }
  gs.parameters().solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 2000};
  const auto& rj = jacobi.step(5e-4);
  const auto& rg = gs.step(5e-4);
  INFO("Jacobi sweeps " << rj.solver.iterations << ", Gauss-Seidel sweeps " << rg.solver.iterations);
  REQUIRE(rj.solver.converged);
  REQUIRE(rg.solver.converged);
  CHECK(rj.solver.measures.natural_map_error < 1e-5);
  CHECK(rg.solver.measures.natural_map_error < 1e-4);
  const double weight = test::total_mass(gs) * test::g;
  CHECK(jacobi.wall_reaction(jfloor).z() == Approx(gs.wall_reaction(floor).z()).epsilon(1e-2));
  CHECK(gs.wall_reaction(floor).z() == Approx(weight).epsilon(2e-3));
}
