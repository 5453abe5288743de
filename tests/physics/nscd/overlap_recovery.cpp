// SPDX-License-Identifier: MIT
// The two optional impact settings of the non-smooth laws (contact/laws/impact.hpp): overlap
// recovery (an overlapping contact separates at min(−g/Δt, v_rec) at least) and the bounce
// threshold (approaches slower than v_b take the inelastic form under Newton's law).
#include <catch2/catch.hpp>

#include <cmath>

#include "pile_support.hpp"

using namespace moreau;

namespace {
constexpr double radius = 0.5;  // binary fractions: gaps and positions are exact
constexpr double dt = 1e-3;

template <class Config>
world<Config> sphere_on_floor(const typename Config::contact_law::parameters& law, vec3<double> gravity, double gap0,
                              double v0 = 0) {
  world<Config> w{{.gravity = gravity, .contact_law = law}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({radius}, {.position = {0, 0, radius + gap0}, .velocity = {0, 0, v0}, .material = m});
  return w;
}
}  // namespace

// Without gravity a sphere sunk by δ into the floor: the law as MODEL.md states it leaves the
// overlap and the sphere at rest; with v_rec the sphere leaves at exactly v_rec (the smallest
// separation speed the constraint allows), the overlap shrinks by θ v_rec Δt in the first step
// and by v_rec Δt in each later one, for both frictional and frictionless laws and both forms.
TEMPLATE_TEST_CASE("overlap recovery pushes an overlap out at the recovery speed", "[nscd][impact][recovery]",
                   defaults<double>, test::frictionless_config) {
  const double overlap = 1e-3, v_rec = 0.1;  // v_rec Δt = 1e-4: ten steps to recover
  for (const auto form : {contact::impact::inelastic, contact::impact::newton}) {
    CAPTURE(int(form));
    typename TestType::contact_law::parameters law{};
    law.form = form;
    {
      auto w = sphere_on_floor<TestType>(law, {0, 0, 0}, -overlap);
      for (int k = 0; k < 20; ++k) w.step(dt);
      CHECK(w.bodies().position[0].z() == radius - overlap);
      CHECK(w.bodies().velocity[0].z() == 0.0);
    }
    law.recovery_speed = v_rec;
    auto w = sphere_on_floor<TestType>(law, {0, 0, 0}, -overlap);
    w.step(dt);
    CHECK(w.bodies().velocity[0].z() == Approx(v_rec).epsilon(1e-12));
    CHECK(w.bodies().position[0].z() == Approx(radius - overlap + 0.5 * v_rec * dt).epsilon(1e-12));
    w.step(dt);
    CHECK(w.bodies().position[0].z() == Approx(radius - overlap + 1.5 * v_rec * dt).epsilon(1e-12));
    for (int k = 0; k < 20; ++k) w.step(dt);
    // Out of the floor, and flying at the recovery speed: the energy it added is ½ m v_rec².
    CHECK(w.bodies().position[0].z() > radius);
    CHECK(w.bodies().velocity[0].z() == Approx(v_rec).epsilon(1e-12));
  }
}

// Under gravity an overlap smaller than v_rec Δt goes in one step (θ of it) and the rest decays
// geometrically: after 40 steps the sphere rests on the floor with no overlap, the reaction is
// its weight, and it never moved faster than the recovery speed.
TEST_CASE("overlap recovery: a sunk sphere ends resting on the floor, reaction = weight", "[nscd][impact][recovery]") {
  world<defaults<double>> w{{.contact_law = {.recovery_speed = 0.1}}};
  const auto m = w.add_material({.density = 1000});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  w.add_body({radius}, {.position = {0, 0, radius - 2e-5}, .material = m});
  double fastest = 0;
  for (int k = 0; k < 40; ++k) {
    w.step(dt);
    fastest = std::max(fastest, std::abs(w.bodies().velocity[0].z()));
  }
  CHECK(fastest <= 0.1 + 1e-12);
  CHECK(std::abs(w.bodies().position[0].z() - radius) < 1e-12);
  CHECK(std::abs(w.bodies().velocity[0].z()) < 1e-12);
  const double weight = test::total_mass(w) * test::g;
  CHECK(w.wall_reaction(floor).z() == Approx(weight).epsilon(1e-9));
}

// Two overlapping spheres in free space separate at v_rec relative speed; the push is an
// internal impulse, so linear momentum stays zero to round-off.
TEST_CASE("overlap recovery between two spheres keeps momentum", "[nscd][impact][recovery]") {
  world<defaults<double>> w{{.gravity = {0, 0, 0}, .contact_law = {.recovery_speed = 0.05}}};
  const auto m = w.add_material({.density = 1000});
  w.add_body({radius}, {.position = {0, 0, 0}, .material = m});
  w.add_body({0.25}, {.position = {0.7, 0, 0}, .material = m});  // 0.05 overlap, mass ratio 8
  for (int k = 0; k < 3; ++k) w.step(dt);
  const auto& v = w.bodies().velocity;
  CHECK((v[1] - v[0]).x() == Approx(0.05).epsilon(1e-12));
  CHECK(test::linear_momentum(w).norm() < 1e-15);
}

// Newton's law with a bounce threshold v_b: an impact faster than v_b keeps v⁺ = −e v⁻, a
// slower one stops dead (e = 0 below the threshold), and a sphere resting under gravity with
// e = 0.5 stays exactly on the floor (no chatter).
TEST_CASE("bounce threshold: slow approaches are inelastic, fast ones keep e", "[nscd][impact][bounce]") {
  const contact::signorini_coulomb::parameters law{.restitution = 0.5, .form = contact::impact::newton, .bounce_speed = 0.1};
  {
    auto w = sphere_on_floor<defaults<double>>(law, {0, 0, 0}, 0.0, -2.0);
    w.step(dt);
    CHECK(w.bodies().velocity[0].z() == Approx(1.0).epsilon(1e-12));
  }
  {
    auto w = sphere_on_floor<defaults<double>>(law, {0, 0, 0}, 0.0, -0.05);
    w.step(dt);
    CHECK(w.bodies().velocity[0].z() == Approx(0.0).margin(1e-14));  // to round-off (FMA: a few ulps)
  }
  {
    auto w = sphere_on_floor<defaults<double>>(law, {0, 0, -test::g}, 0.0);
    for (int k = 0; k < 1000; ++k) w.step(dt);
    CHECK(w.bodies().position[0].z() == radius);
    CHECK(w.bodies().velocity[0].z() == Approx(0.0).margin(1e-14));
  }
}

// Without the threshold, the same slow approach bounces: the threshold is what stopped it.
TEST_CASE("bounce threshold 0 keeps Newton's law at every speed", "[nscd][impact][bounce]") {
  auto w = sphere_on_floor<defaults<double>>({.restitution = 0.5, .form = contact::impact::newton}, {0, 0, 0}, 0.0, -0.05);
  w.step(dt);
  CHECK(w.bodies().velocity[0].z() == Approx(0.025).epsilon(1e-12));
}

// A pile of 300 beads dropped from a lattice with Newton's law at e = 0.5 (the canon deposit's
// law, at test size): with the bounce threshold (0.05 m/s) and overlap recovery (1e-3 m/s) it
// settles in 0.3 s with its largest overlap below 1e-4 of the smallest radius (measured
// 1.5e-5; without both settings the impacts leave 4.5e-2 for good), the floor carries the
// weight, and what still moves is a rattler rolling on the floor (KE/max 7e-6; rolling is free,
// there is no rolling resistance).
TEST_CASE("Newton pile with bounce threshold and recovery settles without overlaps", "[nscd][impact][recovery]") {
  world<defaults<double>> w{{.contact_law = {.friction = 0.3,
                                             .restitution = 0.5,
                                             .form = contact::impact::newton,
                                             .recovery_speed = 1e-3,
                                             .bounce_speed = 0.05},
                             .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 100}}};
  const test::pile_geometry geometry{};
  const auto floor = test::build_pile(w, 300, geometry);
  double max_ke = 0;
  for (int k = 0; k < 1500; ++k) {
    w.step(2e-4);
    max_ke = std::max(max_ke, w.kinetic_energy());
  }
  double overlap = 0;
  const auto& b = w.bodies();
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    overlap = std::max(overlap, b.shape[i].radius - b.position[i].z());
    for (std::size_t j = i + 1; j < w.body_count(); ++j)
      overlap = std::max(overlap, b.shape[i].radius + b.shape[j].radius - (b.position[i] - b.position[j]).norm());
  }
  CHECK(overlap < 1e-4 * geometry.r_min);
  CHECK(w.kinetic_energy() < 1e-5 * max_ke);
  CHECK(w.wall_reaction(floor).z() == Approx(test::total_mass(w) * test::g).epsilon(1e-3));
}
