// SPDX-License-Identifier: MIT
// NLGS with Anderson acceleration (solvers/accelerated_gauss_seidel.hpp) in a world of polyhedra:
// the statics of a stack, the same stopping rule as plain NLGS, fewer sweeps, clear errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "polyhedra_support.hpp"

using namespace moreau;
using test::total_mass;

namespace {

struct accelerated_config : test::polyhedra_config {
  using solver = solvers::accelerated_gauss_seidel<>;
};

struct stack_result {
  long sweeps = 0;
  int converged_steps = 0;
  double reaction_error = 0, top_sink = 0;
};

// Ten 1 cm cubes (1000 kg/m³) stacked on a plane, touching, 100 steps of 1 ms solved to QM/16
// 1e-8 from a cold start: four redundant corners per face, so NLGS creeps through the stack's
// statically indeterminate modes. (With every other cube at 1 kg/m³, the mass-ratio stack of
// issue #28, neither solver meets 1e-6 in 10 000 sweeps: 22 and 51 of 100 steps.)
template <class Config> stack_result stack_of_cubes() {
  world<Config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 10, .max_checks = 1000}}};
  const auto m = w.add_material({.density = 1000});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  const double edge = 0.01;
  for (int k = 0; k < 10; ++k) w.add_body(shapes::cube(edge), {.position = {0, 0, edge * (k + 0.5)}, .material = m});
  const double weight = total_mass(w) * test::g;
  stack_result r;
  for (int step = 0; step < 100; ++step) {
    const auto& rep = w.step(1e-3);
    r.sweeps += rep.solver.iterations;
    r.converged_steps += rep.solver.converged ? 1 : 0;
    if (step >= 50)
      r.reaction_error = std::max(r.reaction_error, std::abs(w.wall_reaction(floor).z() - weight) / weight);
  }
  r.top_sink = edge * 9.5 - w.bodies().position[9].z();
  return r;
}

}  // namespace

// Measured (deterministic): NLGS 78 870 sweeps, 6 steps at the cap; accelerated 2 680 sweeps,
// every step converged, floor reaction within 2.5e-7 of the weight, top cube 6.5e-11 m low.
TEST_CASE("Anderson-accelerated NLGS holds a stack of cubes, converged, in a tenth of NLGS's sweeps",
          "[rigid][polyhedra][solver]") {
  const stack_result plain = stack_of_cubes<test::polyhedra_config>();
  const stack_result fast = stack_of_cubes<accelerated_config>();
  std::printf(
      "# stack of cubes: sweeps NLGS %ld, accelerated %ld; converged steps %d / %d; reaction error %.2e / %.2e; "
      "sink %.2e / %.2e m\n",
      plain.sweeps, fast.sweeps, plain.converged_steps, fast.converged_steps, plain.reaction_error, fast.reaction_error,
      plain.top_sink, fast.top_sink);
  CHECK(fast.converged_steps == 100);
  // Statics: the floor carries the stack's weight, and the stack does not sink.
  CHECK(fast.reaction_error < 1e-6);
  CHECK(std::abs(fast.top_sink) < 1e-9);
  CHECK(fast.sweeps * 10 < plain.sweeps);
}

TEST_CASE("Anderson-accelerated NLGS refuses a history depth or period out of range", "[rigid][solver][errors]") {
  using solver = solvers::accelerated_gauss_seidel<>;
  solver::parameters p;
  p.depth = 0;
  CHECK_THROWS_WITH(solver::validate(p, "test"), Catch::Contains("depth") && Catch::Contains("0"));
  p.depth = 5;
  p.period = 0;
  CHECK_THROWS_WITH(solver::validate(p, "test"), Catch::Contains("period") && Catch::Contains("0"));
}
