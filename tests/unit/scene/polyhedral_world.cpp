// SPDX-License-Identifier: MIT
// A world with polyhedra, its bookkeeping: bad input, removal with warm start, material
// changes, the inner wall of a tube (scene/world.hpp, particles/rigid_body_store.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <moreau/moreau.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
struct mixed_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
};
}  // namespace

// Bad input names the value: NaN, a non-unit orientation, a negative radius, a step that moves
// a body by more than half its inscribed radius.
TEST_CASE("polyhedral world: bad input gets a clear error", "[scene][polyhedra][bad_input]") {
  world<mixed_config> w;
  const auto m = w.add_material({.density = 2500});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(w.add_body(shapes::cube(0.01), {.position = {0, nan, 0}, .material = m}),
                    Contains("position must be finite"));
  CHECK_THROWS_WITH(w.add_body(shapes::cube(0.01), {.orientation = quat<double>(2, 0, 0, 0), .material = m}),
                    Contains("orientation must be a unit quaternion (got 2)"));
  CHECK_THROWS_WITH(w.add_body(shapes::sphere<double>{-1e-3}, {.material = m}), Contains("radius must be finite and > 0"));
  CHECK_THROWS_WITH(w.add_body(shapes::cube(0.01), {.material = 7}), Contains("material index out of range"));
  w.add_body(shapes::cube(0.01), {.velocity = {100, 0, 0}, .material = m});  // inscribed radius 5 mm
  CHECK_THROWS_WITH(w.step(1e-4), Contains("time step too large") && Contains("got 2"));
  CHECK_NOTHROW(w.step(1e-5));  // 1 mm per step: ratio 0.2
  w.bodies().angular_velocity[0] = {0, nan, 0};
  CHECK_THROWS_WITH(w.step(1e-5), Contains("angular velocity of body id 0 is not finite"));
}

// Removing a body keeps the others' warm start: two cubes at rest on a floor, the first is
// removed, and the second's next step is converged after its first sweep with the same impulses.
TEST_CASE("polyhedral world: removing a body keeps the warm start of the others", "[scene][polyhedra]") {
  world<mixed_config> w{{.solver = {.tolerance = 1e-10, .sweeps_per_check = 5, .max_checks = 200}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  const auto left = w.add_body(shapes::cube(0.01), {.position = {-0.02, 0, 0.005}, .material = m});
  const auto right = w.add_body(shapes::cube(0.01), {.position = {0.02, 0, 0.005}, .material = m});
  for (int k = 0; k < 20; ++k) w.step(1e-3);
  std::vector<vec3<double>> before;
  for (std::size_t k = 0; k < w.contacts().size(); ++k)
    if (w.bodies().id[w.contacts()[k].a] == right) before.push_back(world<mixed_config>::world_impulse(w.contacts()[k]));
  REQUIRE(before.size() == 4);
  CHECK(w.remove_bodies_if_not([&](std::size_t slot) { return w.bodies().id[slot] != left; }) == 1);
  REQUIRE(w.body_count() == 1);
  CHECK(w.bodies().id[0] == right);
  const auto& rep = w.step(1e-3);
  CHECK(rep.contacts == 4);
  CHECK(rep.solver.iterations == 1);
  CHECK(rep.solver.converged);
  vec3<double> total_before = vec3<double>::Zero(), total_after = vec3<double>::Zero();
  for (const auto& p : before) total_before += p;
  for (const auto& c : w.contacts()) total_after += world<mixed_config>::world_impulse(c);
  CHECK((total_after - total_before).norm() < 1e-9 * total_before.norm());
}

// A new material changes mass and inertia with the density: the floor then carries the new weight.
TEST_CASE("polyhedral world: a body's material sets its mass and inertia", "[scene][polyhedra]") {
  world<mixed_config> w;
  const auto light = w.add_material({.density = 1000});
  const auto heavy = w.add_material({.density = 4000});
  const auto floor = w.add(boundaries::plane<double>{}, light);
  const auto box = shapes::box(0.01, 0.02, 0.03);
  w.add_body(box, {.position = {0, 0, 0.005}, .material = light});
  const vec3<double> inertia = w.bodies().principal_inertia[0];
  w.set_body_material(0, heavy);
  CHECK(1 / w.bodies().inverse_mass[0] == Approx(4000 * 6e-6).epsilon(1e-12));
  CHECK((w.bodies().principal_inertia[0] - 4 * inertia).norm() < 1e-12 * inertia.norm());
  for (int k = 0; k < 10; ++k) w.step(1e-3);
  CHECK(w.wall_reaction(floor).z() == Approx(4000 * 6e-6 * 9.81).epsilon(1e-6));
}

// A cube thrown sideways in a tube (no gravity) stops at the inner wall without passing it
// (inelastic), and slides along it with friction only.
TEST_CASE("polyhedral world: a cube against the inner wall of a tube", "[scene][polyhedra][cylinder]") {
  world<mixed_config> w{{.gravity = {0, 0, 0}, .contact_law = {.friction = 0.0}}};
  const auto m = w.add_material({.density = 2500});
  const auto tube = w.add(boundaries::cylinder<double>{.origin = {0, 0, -0.05}, .axis = {0, 0, 1}, .radius = 0.02,
                                                       .length = 0.1},
                          m);
  w.add_body(shapes::cube(0.01), {.velocity = {0.5, 0, 0.1}, .material = m});
  bool touched = false;
  double outermost = 0;
  for (int k = 0; k < 600; ++k) {  // the corner reaches the wall after ~260 steps
    w.step(1e-4);
    for (std::size_t c = 0; c < w.contacts().size(); ++c) touched = touched || w.touches(c, tube);
    const auto& q = w.bodies().orientation[0];
    for (const auto& v : w.polyhedron(0).vertices())
      outermost = std::max(outermost, (w.bodies().position[0] + q * v).head<2>().norm());
  }
  CHECK(touched);
  CHECK(outermost < 0.02 * (1 + 1e-6));
  CHECK(std::abs(w.bodies().velocity[0].x()) < 1e-6);  // the normal velocity is gone (e = 0)
  CHECK(w.bodies().velocity[0].z() == Approx(0.1).epsilon(1e-9));  // frictionless: the axial one stays
}
