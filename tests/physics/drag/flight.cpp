// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
struct jet_flight : defaults<double> {
  using contact_law = contact::frictionless;
  using kinematics = translation_only;
  using drag = moreau::drag::quadratic;
};

// A lone bead launched at v0 along −z from the exit plane z = 0; air acts for z ≤ 0 only.
struct flight_result {
  double distance, speed, time, lambda;
};
flight_result fly(double density, double diameter, double v0, double distance, double dt) {
  world<jet_flight> w{{.gravity = {0, 0, 0},
                       .drag = {.air_density = 1.204, .drag_coefficient = 0.44,
                                .region = {.point = {0, 0, 0}, .normal = {0, 0, -1}}}}};
  const auto m = w.add_material({.density = density});
  w.add_body({diameter / 2}, {.position = {0, 0, 0}, .velocity = {0, 0, -v0}, .material = m});
  while (-w.bodies().position[0].z() < distance) w.step(dt);
  const double lambda = 8 * density * (diameter / 2) / (3 * 1.204 * 0.44);
  return {-w.bodies().position[0].z(), -w.bodies().velocity[0].z(), w.time(), lambda};
}
}  // namespace

// MODEL.md §8.2 check 1: v(x) = v0 exp(−x/λ) and x(t) = λ ln(1 + v0 t/λ) to 1e-6 over 10 mm
// with Δt = 1e-9 s, λ = 8 ρ r/(3 ρ_air C_d): 1.86 m for garnet, 0.75 m for a water bead (d = 180 µm).
TEST_CASE("quadratic drag: a lone bead follows v(x) = v0 exp(-x/lambda)", "[drag][physics]") {
  for (const double density : {4100.0, 1650.0}) {
    const auto f = fly(density, 180e-6, 319.0, 0.01, 1e-9);
    CAPTURE(density, f.lambda);
    CHECK(f.lambda == Approx(density == 4100.0 ? 1.86 : 0.75).epsilon(0.01));
    CHECK(f.speed / 319.0 == Approx(std::exp(-f.distance / f.lambda)).epsilon(1e-6));
    CHECK(f.distance == Approx(f.lambda * std::log1p(319.0 * f.time / f.lambda)).epsilon(1e-6));
    // The loss over 10 mm is what MODEL.md §3.3 states: < 1 % for garnet, 1–3 % for water beads.
    CHECK(1 - f.speed / 319.0 < (density == 4100.0 ? 0.01 : 0.03));
  }
}

// Inside the canon (z > 0) the air does not act: the bead keeps v0 until the exit plane.
TEST_CASE("quadratic drag acts only in its region", "[drag][physics]") {
  world<jet_flight> w{{.gravity = {0, 0, 0}, .drag = {.region = {.point = {0, 0, 0}, .normal = {0, 0, -1}}}}};
  const auto m = w.add_material({.density = 4100});
  w.add_body({90e-6}, {.position = {0, 0, 5e-3}, .velocity = {0, 0, -300}, .material = m});
  while (w.bodies().position[0].z() > 1e-6) {
    w.step(1e-9);
    if (w.bodies().position[0].z() > 1e-6) REQUIRE(w.bodies().velocity[0].z() == -300.0);
  }
  for (int k = 0; k < 100; ++k) w.step(1e-9);
  CHECK(w.bodies().velocity[0].z() > -300.0);
}

// Stokes drag: exact exponential relaxation to the fluid velocity, any Δt (no overshoot).
TEST_CASE("Stokes drag relaxes the velocity as exp(-t/tau)", "[drag][physics]") {
  struct slow_flow : jet_flight {
    using drag = moreau::drag::stokes;
  };
  world<slow_flow> w{{.gravity = {0, 0, 0}, .drag = {.dynamic_viscosity = 1e-3}}};
  const auto m = w.add_material({.density = 2500});
  const double r = 50e-6;
  w.add_body({r}, {.velocity = {0.01, 0, 0}, .material = m});
  const double mass = 2500 * 4.0 / 3.0 * math::pi<double> * r * r * r;
  const double tau = mass / (6 * math::pi<double> * 1e-3 * r);
  integrate(w, tau / 50, 2 * tau);
  CHECK(w.bodies().velocity[0].x() == Approx(0.01 * std::exp(-2.0)).epsilon(1e-12));
  integrate(w, 10 * tau, 1000 * tau);  // huge steps: still monotone, no overshoot
  CHECK(w.bodies().velocity[0].x() >= 0.0);
  CHECK(w.bodies().velocity[0].x() < 1e-12);
}
