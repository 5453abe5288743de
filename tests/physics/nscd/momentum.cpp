// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace moreau;

// Newton's cradle, 5 equal touching spheres, frictionless, e = 1 at every contact: the
// Moreau–Jean scheme treats the impacts as simultaneous (one LCP), whose unique solution is
// V_1 = (2 − n)/n v = −3/5 v and V_2..5 = 2/n v = 2/5 v. Momentum and kinetic energy are
// both conserved, but the outcome is not the sequential one of a real cradle (V_5 = v), the
// known limit of Newton's law for simultaneous impacts (Acary & Brogliato 2008, §4.1).
TEST_CASE("Newton's cradle: Moreau-Jean gives the simultaneous-impact LCP solution", "[nscd][impact]") {
  world<test::frictionless_config> w{{.gravity = {0, 0, 0},
                                      .contact_law = {.restitution = 1.0, .form = contact::impact::newton},
                                      .solver = {.tolerance = 1e-13, .sweeps_per_check = 10, .max_checks = 1000}}};
  const auto m = w.add_material({.density = 1000});
  const double v = 1.0;
  for (int i = 0; i < 5; ++i)
    w.add_body({0.5}, {.position = {double(i), 0, 0}, .velocity = {i == 0 ? v : 0.0, 0, 0}, .material = m});
  const double e0 = w.kinetic_energy();
  const vec3<double> p0 = test::linear_momentum(w);
  w.step(1e-3);
  REQUIRE(w.last_report().contacts == 4);
  CHECK(w.bodies().velocity[0].x() == Approx(-0.6 * v).margin(1e-10));
  for (int i = 1; i < 5; ++i) CHECK(w.bodies().velocity[std::size_t(i)].x() == Approx(0.4 * v).margin(1e-10));
  CHECK(w.kinetic_energy() == Approx(e0).epsilon(1e-10));
  CHECK((test::linear_momentum(w) - p0).norm() <= 1e-15 * p0.norm());
  for (int k = 0; k < 20; ++k) w.step(1e-3);
  CHECK(w.kinetic_energy() == Approx(e0).epsilon(1e-9));
}

// An oblique frictional collision of two spinning spheres: both impulses act at one point
// (halfway across the gap, from the detection configuration), so linear and angular
// momentum about the origin are conserved to round-off.
TEST_CASE("two-body collisions conserve linear and angular momentum", "[nscd][momentum]") {
  world<defaults<double>> w{{.gravity = {0, 0, 0}, .contact_law = {.friction = 0.5}}};
  const auto m1 = w.add_material({.density = 2500});
  const auto m2 = w.add_material({.density = 7800});
  w.add_body({0.010}, {.position = {0, 0, 0}, .velocity = {1.0, 0.3, 0.1}, .angular_velocity = {10, 20, 30},
                       .material = m1});
  w.add_body({0.012}, {.position = {0.0225, 0.004, 0.001}, .velocity = {-0.5, 0.2, 0.0},
                       .angular_velocity = {-5, 0, 15}, .material = m2});
  const vec3<double> p0 = test::linear_momentum(w), l0 = test::angular_momentum(w);
  int contact_steps = 0;
  for (int k = 0; k < 40; ++k) contact_steps += w.step(1e-4).contacts > 0;
  REQUIRE(contact_steps > 0);
  CHECK((test::linear_momentum(w) - p0).norm() <= 1e-14 * p0.norm());
  CHECK((test::angular_momentum(w) - l0).norm() <= 1e-13 * l0.norm());
}
