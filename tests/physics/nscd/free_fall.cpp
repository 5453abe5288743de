// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace moreau;

// With a constant force the θ = 1/2 scheme is the trapezoidal rule on v, exact for q(t).
TEST_CASE("free fall matches q0 + v0 t + g t^2/2 exactly for theta = 0.5", "[nscd][integrator]") {
  world<defaults<double>> w{{.gravity = {0.0, 0.0, -9.81}}};
  const auto m = w.add_material({.density = 1000});
  const vec3<double> q0{0.1, -0.2, 3.0}, v0{1.5, 0.25, 4.0};
  w.add_body({0.01}, {.position = q0, .velocity = v0, .material = m});
  const double dt = 1e-3;
  const auto totals = integrate(w, dt, 0.5);
  REQUIRE(totals.steps == 500);
  const double t = w.time();
  const vec3<double> expected = q0 + v0 * t + 0.5 * t * t * vec3<double>(0, 0, -9.81);
  CHECK((w.bodies().position[0] - expected).norm() < 1e-12);
  CHECK((w.bodies().velocity[0] - (v0 + t * vec3<double>(0, 0, -9.81))).norm() < 1e-12);
}

// θ = 1 (implicit Euler on positions) is only first order: error = θ-dependent g t Δt/2.
TEST_CASE("free fall with theta = 1 has the first-order position error g t dt / 2", "[nscd][integrator]") {
  world<defaults<double>> w{{.integrator = {.theta = 1.0}}};
  const auto m = w.add_material({.density = 1000});
  w.add_body({0.01}, {.position = {0, 0, 0}, .material = m});
  const double dt = 1e-3;
  integrate(w, dt, 0.2);
  const double t = w.time();
  const double exact = -0.5 * 9.81 * t * t;
  CHECK(w.bodies().position[0].z() - exact == Approx(-0.5 * 9.81 * t * dt).epsilon(1e-9));
}
