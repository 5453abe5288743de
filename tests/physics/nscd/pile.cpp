// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>

#include "support.hpp"

using namespace moreau;

// 1000 polydisperse spheres (radius ratio 2) dropped from a staggered lattice into a
// cylinder on a floor, inelastic contacts (e = 0), μ = 0.4 between spheres and on the floor,
// frictionless tube wall (so the floor carries the whole weight: no Janssen effect).
// Settled at tolerance 1e-3 until at rest, then measured at 1e-4: the floor reaction equals
// the weight, both convergence families are below tolerance, and the total energy (kinetic +
// gravity) never grows by more than the solver tolerance allows (1e-3 tol relative, per step).
// IQS never pushes an overlap back out, so the residual velocities of the settling solves
// (tolerance 1e-3) leave overlaps of ~0.2 % of a radius; they are bounded at 0.5 %.
TEST_CASE("a random pile of 1000 polydisperse spheres settles: floor reaction = weight", "[nscd][pile]") {
  double tol = 1e-3;
  world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                             .solver = {.tolerance = tol, .sweeps_per_check = 10, .max_checks = 500}}};
  const auto grain = w.add_material({.density = 2500});
  const auto tube_wall = w.add_material({.density = 2500});
  w.set_interaction(grain, tube_wall, {.friction = 0.0, .restitution = 0.0});
  const auto floor = w.add(boundaries::plane<double>{}, grain);
  const double R = 0.02, r_min = 0.0006, r_max = 0.0012;
  w.add(boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = R, .length = 0.2}, tube_wall);
  split_mix64 rng(7);
  const double spacing = 2 * r_max + 2e-5;
  int placed = 0;
  for (int layer = 0; placed < 1000; ++layer)
    for (int i = -30; i <= 30 && placed < 1000; ++i)
      for (int j = -30; j <= 30 && placed < 1000; ++j) {
        const double shift = (layer % 2) * spacing / 2;
        const vec3<double> x{i * spacing + shift, j * spacing + shift, r_max + 1e-5 + layer * spacing};
        if (std::hypot(x.x(), x.y()) > R - r_max - 1e-5) continue;
        w.add_body({r_min + (r_max - r_min) * rng.uniform()}, {.position = x, .material = grain});
        ++placed;
      }
  const double weight = test::total_mass(w) * test::g;
  const double dt = 5e-4;
  double energy = w.kinetic_energy() + w.potential_energy();
  const double energy_scale = std::abs(energy);
  double max_gain_over_tol = 0;
  const auto track_energy = [&] {
    const double e = w.kinetic_energy() + w.potential_energy();
    max_gain_over_tol = std::max(max_gain_over_tol, (e - energy) / energy_scale / tol);
    energy = e;
  };
  // Settled means at rest, not a fixed number of steps. When the last rearrangements happen
  // depends on the rounding of every solve (another instruction set, another order of the
  // candidate pairs): after a fixed 550 steps KE/|E| was 5.4e-6 in this build and 1.4e-5 in
  // one with fused multiply-adds, caught in a late collapse. Both then creep down slowly
  // (KE/|E| 6.5e-6 and 4.0e-6 after 1 000 steps, 2.4e-6 and 2.7e-6 after 3 900, one sweep a
  // step): so at least 500 steps, then until KE < 5e-6 |E|, half the bound checked below
  // (reached after 1 082 and 817 steps).
  int settle_steps = 0;
  for (; settle_steps < 500 || (settle_steps < 3000 && w.kinetic_energy() >= 5e-6 * energy_scale); ++settle_steps) {
    w.step(dt);
    track_energy();
  }
  INFO("settled after " << settle_steps << " steps");
  REQUIRE(w.kinetic_energy() < 5e-6 * energy_scale);
  tol = w.parameters().solver.tolerance = 1e-4;
  double reaction = 0;
  const int averaging_steps = 20;
  for (int k = 0; k < 50; ++k) {
    const auto& rep = w.step(dt);
    track_energy();
    CHECK(rep.solver.converged);
    if (k >= 50 - averaging_steps) reaction += w.wall_reaction(floor).z() / averaging_steps;
  }
  const auto& rep = w.last_report();
  INFO("contacts " << rep.contacts << " iterations " << rep.solver.iterations << " KE/|E| "
                   << w.kinetic_energy() / energy_scale << " max energy gain/tol " << max_gain_over_tol
                   << " max interpenetration " << rep.max_interpenetration);
  CHECK(rep.contacts > 2500);
  CHECK(w.kinetic_energy() < 1e-5 * energy_scale);
  CHECK(reaction == Approx(weight).epsilon(1e-3));
  CHECK(rep.solver.error < tol);
  CHECK(rep.solver.measures.natural_map_error < tol);
  CHECK(max_gain_over_tol < 1e-3);
  CHECK(rep.max_interpenetration < 5e-3);
}
