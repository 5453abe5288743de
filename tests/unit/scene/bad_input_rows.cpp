// SPDX-License-Identifier: MIT
// The rows of docs/bad_input.md that bad_input.cpp does not reach: a bad angular velocity or
// orientation at add_body, the explicit integrators' step guard, the solvers' sweep and check
// counts, projected Jacobi's relaxation rule, the cylinder's length and axis, the detection
// margins, and the compliant laws' moduli. Each error names the value.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <moreau/moreau.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
struct hertz_verlet : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
};
struct spring_euler : defaults<double> {
  using contact_law = contact::linear_spring_dashpot;
  using integrator = integrators::symplectic_euler;
};
struct jacobi_world : defaults<double> {
  using solver = solvers::projected_jacobi<>;
};
constexpr double rows_nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("add_body refuses a non-finite angular velocity and a non-unit orientation", "[scene][bad_input]") {
  world<defaults<double>> w;
  const auto m = w.add_material({.density = 2500});
  CHECK_THROWS_WITH(w.add_body(shapes::sphere<double>{1e-3}, {.angular_velocity = {0, rows_nan, 0}, .material = m}),
                    Contains("angular_velocity must be finite"));
  CHECK_THROWS_WITH(w.add_body(shapes::sphere<double>{1e-3}, {.orientation = quat<double>(2, 0, 0, 0), .material = m}),
                    Contains("orientation must be a unit quaternion (got 2)"));
  CHECK(w.body_count() == 0);
  // A unit orientation is kept as given.
  const quat<double> q(std::cos(0.3), std::sin(0.3), 0, 0);
  w.add_body(shapes::sphere<double>{1e-3}, {.orientation = q, .material = m});
  CHECK(w.bodies().orientation[0].coeffs().isApprox(q.coeffs(), 1e-15));
}

TEST_CASE("the explicit integrators' step guard refuses a step that moves a body too far", "[scene][bad_input]") {
  world<hertz_verlet> w;
  const auto m = w.add_material({.density = 2500});
  w.add_body(shapes::sphere<double>{1e-3}, {.velocity = {100, 0, 0}, .material = m});
  // 100 m/s × 1e-5 s = 1 mm = the radius, above max_displacement_ratio = 0.5.
  CHECK_THROWS_WITH(w.step(1e-5), Contains("time step too large") && Contains("(got 1"));
  CHECK_NOTHROW(w.step(1e-8));
}

TEST_CASE("solver sweep and check counts, and projected Jacobi's relaxation, are refused out of range", "[scene][bad_input]") {
  world_definition<defaults<double>> d;
  d.solver.sweeps_per_check = 0;
  CHECK_THROWS_WITH(world<defaults<double>>(d), Contains("solver sweeps_per_check must be >= 1 (got 0)"));
  d = {};
  d.solver.max_checks = 0;
  CHECK_THROWS_WITH(world<defaults<double>>(d), Contains("solver max_checks must be >= 1 (got 0)"));
  world_definition<jacobi_world> j;
  j.solver.relaxation = 1.5;
  CHECK_THROWS_WITH(world<jacobi_world>(j), Contains("Jacobi relaxation must lie in (0, 1] (got 1.5)"));
  j.solver.relaxation = 0;
  CHECK_THROWS_WITH(world<jacobi_world>(j), Contains("Jacobi relaxation must lie in (0, 1]"));
  j.solver.relaxation = 1.0;  // 1 is allowed for Jacobi, not for Gauss–Seidel's (0, 2) rule
  CHECK_NOTHROW(world<jacobi_world>(j));
}

TEST_CASE("a cylinder of zero length or zero axis is refused", "[scene][bad_input]") {
  world<defaults<double>> w;
  CHECK_THROWS_WITH(w.add(boundaries::cylinder<double>{.radius = 1e-3, .length = 0}), Contains("cylinder length"));
  CHECK_THROWS_WITH(w.add(boundaries::cylinder<double>{.axis = {0, 0, 0}, .radius = 1e-3, .length = 1e-2}),
                    Contains("cylinder axis must be finite and non-zero"));
  CHECK_THROWS_WITH(w.add(boundaries::cylinder<double>{.origin = {rows_nan, 0, 0}, .radius = 1e-3, .length = 1e-2}),
                    Contains("cylinder origin must be finite"));
}

TEST_CASE("negative or non-finite detection margins are refused", "[scene][bad_input]") {
  world_definition<defaults<double>> d;
  d.alert_distance = -1e-6;
  CHECK_THROWS_WITH(world<defaults<double>>(d), Contains("alert_distance must be finite and >= 0 (got -1e-06)"));
  d = {};
  d.alert_fraction = rows_nan;
  CHECK_THROWS_WITH(world<defaults<double>>(d), Contains("alert_fraction must be finite and >= 0"));
}

TEST_CASE("Hertz-Mindlin and spring-dashpot moduli out of range are refused", "[scene][bad_input]") {
  world_definition<hertz_verlet> h;
  h.contact_law.young_modulus = 0;
  CHECK_THROWS_WITH(world<hertz_verlet>(h), Contains("young_modulus"));
  h = {};
  h.contact_law.poisson_ratio = 0.6;
  CHECK_THROWS_WITH(world<hertz_verlet>(h), Contains("poisson_ratio must lie in (-1, 0.5) (got 0.6)"));
  world_definition<spring_euler> s;
  s.contact_law.normal_stiffness = -1;
  CHECK_THROWS_WITH(world<spring_euler>(s), Contains("normal_stiffness"));
  s = {};
  s.contact_law.tangential_ratio = rows_nan;
  CHECK_THROWS_WITH(world<spring_euler>(s), Contains("tangential_ratio must be finite and >= 0"));
}
