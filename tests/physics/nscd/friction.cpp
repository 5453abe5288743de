// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "support.hpp"

using namespace moreau;

// A sphere launched sliding (v0, ω = 0) on a plane: friction μ m g decelerates the centre at
// μ g and spins it up at 5 μ g/(2 r) until v = r ω, at t* = 2 v0/(7 μ g), v = 5/7 v0; then it
// rolls without slip. x(T) = v0 t* − μ g t*²/2 + 5/7 v0 (T − t*).
TEST_CASE("sliding sphere: decelerates at mu g, then rolls at 5/7 v0", "[nscd][friction]") {
  const double mu = 0.2, v0 = 1.0, r = 0.01, dt = 1e-4;
  world<defaults<double>> w{{.contact_law = {.friction = mu}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({r}, {.position = {0, 0, r}, .velocity = {v0, 0, 0}, .material = m});
  const double t_star = 2 * v0 / (7 * mu * test::g);
  // Sliding phase: after 100 steps, v = v0 − μ g t exactly (one impulse μ p_n per step).
  integrate(w, dt, 100 * dt);
  CHECK(w.bodies().velocity[0].x() == Approx(v0 - mu * test::g * w.time()).epsilon(1e-12));
  CHECK(w.bodies().angular_velocity[0].y() == Approx(2.5 * mu * test::g * w.time() / r).epsilon(1e-12));
  integrate(w, dt, 2 * t_star);
  const double T = w.time();
  CHECK(w.bodies().velocity[0].x() == Approx(5.0 / 7.0 * v0).epsilon(1e-10));
  CHECK(w.bodies().angular_velocity[0].y() * r == Approx(5.0 / 7.0 * v0).epsilon(1e-10));
  const double x_expected = v0 * t_star - 0.5 * mu * test::g * t_star * t_star + 5.0 / 7.0 * v0 * (T - t_star);
  CHECK(w.bodies().position[0].x() == Approx(x_expected).margin(v0 * dt * 1e-2));
  CHECK(std::abs(w.bodies().position[0].z() - r) < 1e-12);
}

// Without rotation a block slides to rest after v0²/(2 μ g).
TEST_CASE("translation_only: a block slides to rest at v^2/(2 mu g)", "[nscd][friction]") {
  const double mu = 0.4, v0 = 2.0, r = 0.01, dt = 1e-4;
  world<test::sliding_block_config> w{{.contact_law = {.friction = mu}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({r}, {.position = {0, 0, r}, .velocity = {v0, 0, 0}, .material = m});
  integrate(w, dt, 1.5 * v0 / (mu * test::g));
  CHECK(w.bodies().velocity[0].norm() < 1e-12);
  CHECK(w.bodies().position[0].x() == Approx(v0 * v0 / (2 * mu * test::g)).margin(mu * test::g * dt * dt));
}

namespace {
// Sphere released on a plane inclined by alpha (rad) about the y axis; returns its down-slope
// speed and r ω after time T.
std::pair<double, double> roll_down(double alpha, double mu, double T) {
  const double r = 0.01, dt = 1e-4;
  world<defaults<double>> w{{.contact_law = {.friction = mu}}};
  const auto m = w.add_material({.density = 2500});
  const vec3<double> n{-std::sin(alpha), 0, std::cos(alpha)};
  w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = n}, m);
  w.add_body({r}, {.position = r * n, .material = m});
  integrate(w, dt, T);
  const vec3<double> downhill{-std::cos(alpha), 0, -std::sin(alpha)};
  const double v = w.bodies().velocity[0].dot(downhill);
  return {v, w.bodies().angular_velocity[0].norm() * r};
}
}  // namespace

// Rolling without slip needs friction (2/7) m g sin α ≤ μ m g cos α, i.e. tan α ≤ 7μ/2.
TEST_CASE("incline: rolls at 5/7 g sin(alpha) below tan(alpha) = 7 mu / 2, slides above", "[nscd][friction]") {
  const double mu = 0.3, T = 0.1;
  const double alpha_star = std::atan(3.5 * mu);  // 46.4°
  SECTION("below the threshold: rolling") {
    const double alpha = alpha_star - 0.05;
    const auto [v, r_omega] = roll_down(alpha, mu, T);
    CHECK(v == Approx(5.0 / 7.0 * test::g * std::sin(alpha) * T).epsilon(1e-9));
    CHECK(r_omega == Approx(v).epsilon(1e-9));
  }
  SECTION("above the threshold: sliding") {
    const double alpha = alpha_star + 0.05;
    const auto [v, r_omega] = roll_down(alpha, mu, T);
    CHECK(v == Approx(test::g * (std::sin(alpha) - mu * std::cos(alpha)) * T).epsilon(1e-9));
    CHECK(r_omega == Approx(2.5 * mu * test::g * std::cos(alpha) * T).epsilon(1e-9));
    CHECK(r_omega < v);
  }
}
