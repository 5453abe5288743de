// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace moreau;

// A sphere at rest on a plane: the mean reaction equals its weight, height never drifts,
// and nothing produces a tangential impulse.
TEST_CASE("a sphere resting on a plane for 10000 steps", "[nscd][rest]") {
  world<defaults<double>> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 1}}};
  const auto m = w.add_material({.density = 2500});
  const auto floor = w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, m);
  const double r = 0.01;
  w.add_body({r}, {.position = {0, 0, r}, .material = m});
  const double weight = test::total_mass(w) * test::g;
  double max_drift = 0, max_tangential = 0, max_reaction_error = 0;
  for (int k = 0; k < 10000; ++k) {
    const auto& rep = w.step(1e-3);
    REQUIRE(rep.contacts == 1);
    REQUIRE(rep.solver.converged);
    max_drift = std::max(max_drift, std::abs(w.bodies().position[0].z() - r));
    const auto& c = w.contacts()[0];
    max_tangential = std::max(max_tangential, std::hypot(c.impulse[1], c.impulse[2]));
    max_reaction_error = std::max(max_reaction_error, std::abs(w.wall_reaction(floor).z() - weight) / weight);
  }
  CHECK(max_reaction_error < 1e-8);
  CHECK(max_drift < 1e-9 * r);
  CHECK(max_tangential == 0.0);
  CHECK(w.bodies().position[0].x() == 0.0);
}

// A column of spheres: the floor carries the weight of all of them, QM/16 converges.
TEST_CASE("a static column of 10 spheres: floor reaction = N m g", "[nscd][rest]") {
  world<defaults<double>> w{{.solver = {.tolerance = 1e-10, .sweeps_per_check = 10, .max_checks = 1000}}};
  const auto m = w.add_material({.density = 2500});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  const double r = 0.005;
  for (int i = 0; i < 10; ++i) w.add_body({r}, {.position = {0, 0, r + 2 * r * i}, .material = m});
  const double weight = test::total_mass(w) * test::g;
  for (int k = 0; k < 200; ++k) w.step(1e-3);
  const auto& rep = w.last_report();
  CHECK(rep.contacts == 10);
  CHECK(rep.solver.converged);
  CHECK(rep.solver.measures.natural_map_error < 1e-8);
  CHECK(w.wall_reaction(floor).z() == Approx(weight).epsilon(1e-5));
  CHECK(std::abs(w.bodies().position[9].z() - 19 * r) < 1e-9 * r);
}
