// SPDX-License-Identifier: MIT
// Polyhedra in a world: resting, sticking and sliding, settling, stacking (issue #5).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "polyhedra_support.hpp"

using namespace moreau;
using test::mixed_config;
using test::polyhedra_config;
using test::total_mass;

namespace {

// Rotation angle between two orientations [rad].
double angle_between(const quat<double>& a, const quat<double>& b) {
  return 2 * std::asin(std::min(1.0, (a.conjugate() * b).vec().norm()));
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
  const double weight = total_mass(w) * test::g;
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

// A cube on an incline (gravity tilted by α, μ = 0.3): it sticks for tan α < μ and slides
// with a = g(sin α − μ cos α) beyond, all four corners sliding, without tipping.
TEST_CASE("a cube on an incline sticks below the friction angle and slides with g(sin a - mu cos a) above",
          "[rigid][polyhedra][friction]") {
  const double mu = 0.3, edge = 0.01, dt = 1e-3;
  const int steps = 500;
  for (const double degrees : {10.0, 15.0, 20.0, 30.0}) {
    const double alpha = degrees * math::pi<double> / 180;
    world<polyhedra_config> w{{.gravity = {test::g * std::sin(alpha), 0, -test::g * std::cos(alpha)},
                               .contact_law = {.friction = mu},
                               .solver = {.tolerance = 1e-8, .sweeps_per_check = 5, .max_checks = 200}}};
    const auto m = w.add_material({.density = 2500});
    w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, m);
    w.add_body(shapes::cube(edge), {.position = {0, 0, edge / 2}, .material = m});
    for (int k = 0; k < steps; ++k) REQUIRE(w.step(dt).solver.converged);
    const double expected = std::max(0.0, test::g * (std::sin(alpha) - mu * std::cos(alpha))) * steps * dt;
    INFO("alpha = " << degrees << " deg");
    CHECK(w.last_report().contacts == 4);
    CHECK(std::abs(w.bodies().velocity[0].x() - expected) < 1e-8 + 1e-6 * expected);
    CHECK(std::abs(w.bodies().velocity[0].z()) < 1e-12);
    CHECK(w.bodies().angular_velocity[0].norm() < 1e-9);
    CHECK(std::abs(w.bodies().position[0].z() - edge / 2) < 1e-9 * edge);
  }
}

// A regular tetrahedron dropped on one edge, tilted by 0.05 rad, tips over and comes to rest
// on a face: three contact points, that face's normal pointing down, the centroid at the
// inradius a/√24 above the floor, at rest.
TEST_CASE("a tetrahedron dropped edge-first settles on a face", "[rigid][polyhedra][rest]") {
  world<polyhedra_config> w{{.solver = {.tolerance = 1e-6, .sweeps_per_check = 10, .max_checks = 100}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  const double edge = 0.01;
  const auto tetra = shapes::regular_tetrahedron(edge);
  const auto& v = tetra.vertices();
  const auto e = tetra.edges()[0];
  const vec3<double> edge_middle = 0.5 * (v[std::size_t(e.first)] + v[std::size_t(e.second)]);
  quat<double> q = quat<double>::FromTwoVectors(edge_middle.normalized(), vec3<double>(0, 0, -1));
  q = quat<double>(Eigen::AngleAxisd(0.05, vec3<double>(1, 0.3, 0).normalized())) * q;
  double lowest = 1;
  for (const auto& x : v) lowest = std::min(lowest, (q * x).z());
  w.add_body(tetra, {.position = {0, 0, -lowest + 0.002}, .orientation = q, .material = m});
  const double mass = total_mass(w);
  double max_penetration = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto& rep = w.step(5e-4);
    REQUIRE(rep.solver.converged);
    max_penetration = std::max(max_penetration, rep.max_interpenetration);
  }
  double down = -1;
  for (const auto& f : tetra.faces()) down = std::max(down, -(w.bodies().orientation[0] * f.normal).z());
  CHECK(w.last_report().contacts == 3);
  CHECK(down > 1 - 1e-9);
  CHECK(std::abs(w.bodies().position[0].z() - edge / std::sqrt(24.0)) < 1e-6 * edge);
  CHECK(w.kinetic_energy() < 1e-12 * mass * test::g * edge);
  CHECK(max_penetration < 1e-6);
}

// Five cubes stacked on a floor stand still for 2000 steps: the floor carries 5 m g, nothing
// moves by more than 1e-6 of an edge or turns by more than 1e-6 rad.
// The first steps start cold and take ~3000 sweeps to 1e-8 (the load runs down the column one
// contact layer per sweep, and four corners per layer share it in a statically indeterminate way).
TEST_CASE("a stack of 5 cubes stands still", "[rigid][polyhedra][rest]") {
  world<polyhedra_config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 10, .max_checks = 1000}}};
  const auto m = w.add_material({.density = 2500});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  const double edge = 0.01;
  const int n = 5;
  for (int i = 0; i < n; ++i) w.add_body(shapes::cube(edge), {.position = {0, 0, edge / 2 + i * edge}, .material = m});
  for (int k = 0; k < 2000; ++k) REQUIRE(w.step(1e-3).solver.converged);
  double moved = 0, turned = 0;
  for (int i = 0; i < n; ++i) {
    moved = std::max(moved, (w.bodies().position[std::size_t(i)] - vec3<double>(0, 0, edge / 2 + i * edge)).norm());
    turned = std::max(turned, angle_between(w.bodies().orientation[std::size_t(i)], quat<double>::Identity()));
  }
  CHECK(w.last_report().contacts == 4 * n);
  CHECK(moved < 1e-6 * edge);
  CHECK(turned < 1e-6);
  CHECK(w.wall_reaction(floor).z() == Approx(total_mass(w) * test::g).epsilon(1e-6));
}

// Spheres beside polyhedra: a sphere resting on a cube and one on the floor. The sphere–floor
// contact has W_αα = diag(w_n, w_t, w_t) and takes the closed form; the cube's contacts do not.
// The floor carries the weight of all three bodies.
TEST_CASE("a mixed shape set: a sphere resting on a cube beside a sphere on the floor", "[rigid][polyhedra][mixed]") {
  world<mixed_config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 5, .max_checks = 200}}};
  const auto m = w.add_material({.density = 2500});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  const double edge = 0.01, r = 0.003;
  w.add_body(shapes::cube(edge), {.position = {0, 0, edge / 2}, .material = m});
  w.add_body(shapes::sphere<double>{r}, {.position = {0.001, 0.0005, edge + r}, .material = m});
  w.add_body(shapes::sphere<double>{r}, {.position = {0.02, 0, r}, .material = m});
  for (int k = 0; k < 2000; ++k) REQUIRE(w.step(1e-3).solver.converged);
  CHECK(w.last_report().contacts == 6);  // 4 cube corners, sphere on cube, sphere on floor
  int isotropic = 0;
  for (std::size_t k = 0; k < w.contacts().size(); ++k) {
    const auto& c = w.contacts()[k];
    if (c.isotropic) {
      ++isotropic;
      CHECK(c.a == 2);
      CHECK(w.touches(k, floor));
    }
  }
  CHECK(isotropic == 1);
  CHECK(w.wall_reaction(floor).z() == Approx(total_mass(w) * test::g).epsilon(1e-6));
  CHECK(std::abs(w.bodies().position[1].z() - edge - r) < 1e-9 * r);
  CHECK(std::abs(w.bodies().position[2].z() - r) < 1e-9 * r);
}
