// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace moreau;

namespace {
template <class Config>
double bounce(contact::impact form, double restitution, double gap0, double v, int steps = 1) {
  world<Config> w{{.gravity = {0, 0, 0}, .contact_law = {.restitution = restitution, .form = form}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  const double r = 0.5;  // exact binary fractions: the gap is exactly gap0
  w.add_body({r}, {.position = {0, 0, r + gap0}, .velocity = {0, 0, -v}, .material = m});
  for (int k = 0; k < steps; ++k) w.step(1e-3);
  return w.bodies().velocity[0].z();
}
}  // namespace

// IQS: a touching sphere stops dead in one step, p_n = m v: v_n = 0 to round-off. Not exactly
// 0.0: with fused multiply-adds (-march=native on an FMA machine) v + w p rounds once and leaves
// a few ulps of v (measured +1.3e-17 m/s from 2 m/s).
TEST_CASE("inelastic impact: v_n = 0 after one step", "[nscd][impact]") {
  CHECK(bounce<defaults<double>>(contact::impact::inelastic, 0.0, 0.0, 2.0) == Approx(0.0).margin(1e-14));
  CHECK(bounce<test::frictionless_config>(contact::impact::inelastic, 0.0, 0.0, 2.0) == Approx(0.0).margin(1e-14));
}

// IQS with an open gap that closes within the step: the sphere arrives exactly on the plane,
// v_{i+1} = −g_m/Δt, then stops; it never bounces.
TEST_CASE("inelastic impact of an open contact lands without bouncing", "[nscd][impact]") {
  const double v = 2.0, dt = 1e-3, gap0 = 0.5 * v * dt;
  world<defaults<double>> w{{.gravity = {0, 0, 0}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({0.5}, {.position = {0, 0, 0.5 + gap0}, .velocity = {0, 0, -v}, .material = m});
  w.step(dt);
  const double gap_m = gap0 - 0.5 * dt * v;  // detection at q_m = q + (1 − θ)Δt v
  CHECK(w.bodies().velocity[0].z() == Approx(-gap_m / dt).margin(1e-12));
  for (int k = 0; k < 5; ++k) w.step(dt);
  CHECK(std::abs(w.bodies().velocity[0].z()) < 1e-12);
  CHECK(w.bodies().position[0].z() >= 0.5 - 1e-12);
}

// Newton: post-impact normal velocity = −e × pre-impact.
TEST_CASE("Newton impact: v_n = -e v_n- for e = 0, 0.5, 1", "[nscd][impact]") {
  for (const double e : {0.0, 0.5, 1.0}) {
    CAPTURE(e);
    CHECK(bounce<defaults<double>>(contact::impact::newton, e, 0.0, 2.0) == Approx(e * 2.0).margin(1e-12));
    CHECK(bounce<test::frictionless_config>(contact::impact::newton, e, 0.0, 2.0) ==
          Approx(e * 2.0).margin(1e-12));
  }
}

// Newton law ignores open contacts: a sphere above the plane flies freely this step.
TEST_CASE("Newton impact: an open contact is not in the problem", "[nscd][impact]") {
  CHECK(bounce<defaults<double>>(contact::impact::newton, 1.0, 0.01, 2.0) == -2.0);
}
