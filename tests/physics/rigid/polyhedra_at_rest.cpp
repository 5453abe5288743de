// SPDX-License-Identifier: MIT
// Polyhedra in a world: resting, sticking and sliding, settling, stacking (issue #5).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <moreau/moreau.hpp>

using namespace moreau;

namespace {

struct polyhedra_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::convex_polyhedron<double>>;
};
struct mixed_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
};

constexpr double g = 9.81;

// Rotation angle between two orientations [rad].
double angle_between(const quat<double>& a, const quat<double>& b) {
  return 2 * std::asin(std::min(1.0, (a.conjugate() * b).vec().norm()));
}

template <class W> double total_mass(const W& w) {
  double m = 0;
  for (double im : w.bodies().inverse_mass) m += 1 / im;
  return m;
}

}  // namespace

// A 1 cm cube resting flat on a plane: the manifold is its 4 bottom corners every step, the
// floor carries its weight, and it neither turns nor sinks.
TEST_CASE("a cube resting on a plane for 10000 steps", "[rigid][polyhedra][rest]") {
  world<polyhedra_config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 5, .max_checks = 100}}};
  const auto m = w.add_material({.density = 2500});
  const auto floor = w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, m);
  const double edge = 0.01;
  w.add_body(shapes::cube(edge), {.position = {0, 0, edge / 2}, .material = m});
  const double weight = total_mass(w) * g;
  double max_reaction_error = 0, max_sink = 0, max_angle = 0, max_shift = 0;
  std::size_t min_points = 99, max_points = 0;
  for (int k = 0; k < 10000; ++k) {
    const auto& rep = w.step(1e-3);
    REQUIRE(rep.solver.converged);
    min_points = std::min(min_points, rep.contacts);
    max_points = std::max(max_points, rep.contacts);
    max_reaction_error = std::max(max_reaction_error, std::abs(w.wall_reaction(floor).z() - weight) / weight);
    max_sink = std::max(max_sink, edge / 2 - w.bodies().position[0].z());
    max_angle = std::max(max_angle, angle_between(w.bodies().orientation[0], quat<double>::Identity()));
    max_shift = std::max(max_shift, w.bodies().position[0].head<2>().norm());
  }
  CHECK(min_points == 4);
  CHECK(max_points == 4);
  CHECK(max_reaction_error < 1e-3);
  CHECK(max_sink < 1e-9 * edge);
  CHECK(max_angle < 1e-6);
  CHECK(max_shift < 1e-9 * edge);
}
