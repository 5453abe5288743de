// SPDX-License-Identifier: MIT
// The coloured order (solvers::order::coloured, the order of the parallel Gauss–Seidel) solves
// the same physics as the shuffled one: a settled pile's floor carries its weight, every step
// converges, and the sweeps a step need are those of the shuffled order within the spread.
#include <catch2/catch.hpp>

#include "pile_support.hpp"

using namespace moreau;

namespace {
// Settles `w`: 1 000 steps of 2e-4 s at tolerance 1e-3, then 100 quenched steps (each ending at
// rest, which removes the last creep that takes pile.cpp thousands of steps). Then 30 quenched
// steps at 1e-4: each starts at rest, so the floor's impulse over a step is the weight's when
// the pile holds by itself. Returns that reaction averaged over the last 20 steps, and the
// sweeps of the 30.
template <class W> std::pair<double, std::uint64_t> settle_and_measure(W& w, wall_handle floor) {
  const double dt = 2e-4;  // beads fall up to 30 mm: |v| dt stays below r_min/2
  const auto quenched_step = [&] {
    const step_report rep = w.step(dt);
    for (auto& v : w.bodies().velocity) v.setZero();
    for (auto& v : w.bodies().angular_velocity) v.setZero();
    w.bodies_changed();
    return rep;
  };
  for (int k = 0; k < 1000; ++k) w.step(dt);
  for (int k = 0; k < 100; ++k) quenched_step();
  w.parameters().solver.tolerance = 1e-4;
  double reaction = 0;
  std::uint64_t sweeps = 0;
  for (int k = 0; k < 30; ++k) {
    const step_report rep = quenched_step();
    CHECK(rep.solver.converged);
    CHECK(rep.solver.error < 1e-4);
    sweeps += rep.solver.iterations;
    if (k >= 10) reaction += w.wall_reaction(floor).z() / 20;
  }
  return {reaction, sweeps};
}
}  // namespace

// 300 polydisperse beads (radius ratio 2), μ = 0.4 on the floor and between beads, a
// frictionless tube: the floor carries the whole weight, to the tolerance's 1e-3 as in pile.cpp.
TEST_CASE("the coloured order settles a pile whose floor carries its weight", "[nscd][coloured]") {
  const test::pile_geometry geometry{.tube_radius = 0.008};
  world<test::coloured_config> w{{.contact_law = {.friction = 0.4},
                                  .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500}}};
  const wall_handle floor = test::build_pile(w, 300, geometry);
  const double weight = test::total_mass(w) * test::g;
  const auto [reaction, sweeps] = settle_and_measure(w, floor);
  INFO("contacts " << w.last_report().contacts << " sweeps " << sweeps);
  CHECK(w.last_report().contacts > 700);
  CHECK(reaction == Approx(weight).epsilon(1e-3));

  // The same pile with the default (shuffled) order: from rest both need a few sweeps a step
  // (the warm start); the coloured order is not allowed to need more than 1.5x as many.
  world<defaults<double>> shuffled{{.contact_law = {.friction = 0.4},
                                    .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500}}};
  const wall_handle floor_s = test::build_pile(shuffled, 300, geometry);
  const auto [reaction_s, sweeps_s] = settle_and_measure(shuffled, floor_s);
  INFO("shuffled sweeps " << sweeps_s << ", its floor reaction / weight " << reaction_s / weight);
  CHECK(double(sweeps) <= 1.5 * double(sweeps_s) + 30);
}
