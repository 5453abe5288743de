// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "pile_support.hpp"

using namespace moreau;

namespace {
// Rolling-sphere position error at T = 2 t* (exact answer known), for one Δt and θ.
double rolling_error(double dt, double theta) {
  const double mu = 0.2, v0 = 1.0, r = 0.01;
  const double t_star = 2 * v0 / (7 * mu * test::g);
  world<defaults<double>> w{{.contact_law = {.friction = mu}, .integrator = {.theta = theta}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({r}, {.position = {0, 0, r}, .velocity = {v0, 0, 0}, .material = m});
  integrate(w, dt, 2 * t_star);
  const double t = w.time();
  const double exact = v0 * t_star - 0.5 * mu * test::g * t_star * t_star + 5.0 / 7.0 * v0 * (t - t_star);
  return std::abs(w.bodies().position[0].x() - exact);
}
}  // namespace

// Work-precision slopes (issue #7): the error falls with Δt at the order the integrator
// claims, within ±0.3 — Moreau–Jean θ = 1/2 is second order in smooth phases, θ = 1 first.
TEST_CASE("error against dt has the order the integrator claims", "[nscd][work_precision]") {
  for (const auto& [theta, order] : {std::pair{0.5, 2.0}, std::pair{1.0, 1.0}}) {
    CAPTURE(theta);
    const double slope = std::log10(rolling_error(1e-3, theta) / rolling_error(1e-4, theta));
    CHECK(slope == Approx(order).margin(0.3));
  }
}

// The run report's phase times are nested intervals of the run: each phase that runs is timed,
// together they fit inside the wall time, and the convergence checks inside the solve. (How
// much of the wall time they cover is a profile, not a pass/fail: benchmarks/.)
TEST_CASE("reported phase times are nested inside the measured wall time", "[nscd][report]") {
  world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                             .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 500}}};
  test::build_pile(w, 200);
  const auto t0 = std::chrono::steady_clock::now();
  const auto totals = integrate(w, 5e-4, 0.1);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double phases = totals.detection_seconds + totals.free_velocity_seconds + totals.solve_seconds +
                        totals.update_seconds + totals.observer_seconds;
  INFO("phases " << phases << " s, wall " << wall << " s");
  CHECK(totals.detection_seconds > 0);
  CHECK(totals.free_velocity_seconds > 0);
  CHECK(totals.solve_seconds > 0);
  CHECK(totals.update_seconds > 0);
  CHECK(totals.check_seconds > 0);
  CHECK(phases <= wall);
  CHECK(totals.check_seconds <= totals.solve_seconds);
}
