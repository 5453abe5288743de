// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <moreau/moreau.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();
using W = world<defaults<double>>;
}  // namespace

// Every invalid input gets a moreau::error that names the value; nothing crashes or runs on.
TEST_CASE("bad radius, density and dt are refused with the value named", "[scene][bad_input]") {
  W w;
  const auto m = w.add_material({.density = 1000});
  CHECK_THROWS_WITH(w.add_body({-0.001}, {.material = m}), Contains("radius must be finite and > 0 (got -0.001)"));
  CHECK_THROWS_WITH(w.add_body({0.0}, {.material = m}), Contains("radius must be finite and > 0 (got 0)"));
  CHECK_THROWS_WITH(w.add_body({not_a_number}, {.material = m}), Contains("radius") && Contains("nan"));
  CHECK_THROWS_WITH(w.add_body({infinite}, {.material = m}), Contains("radius") && Contains("inf"));
  CHECK_THROWS_WITH(w.add_material({.density = -5}), Contains("density must be finite and > 0 (got -5)"));
  CHECK_THROWS_WITH(w.add_material({.density = not_a_number}), Contains("density"));
  CHECK_THROWS_WITH(w.add_body({0.01}, {.material = 7}), Contains("material index out of range") && Contains("(got 7)"));
  w.add_body({0.01}, {.material = m});
  CHECK_THROWS_WITH(w.step(0.0), Contains("dt must be finite and > 0 (got 0)"));
  CHECK_THROWS_WITH(w.step(-1e-3), Contains("dt must be finite and > 0 (got -0.001)"));
  CHECK_THROWS_WITH(w.step(not_a_number), Contains("dt") && Contains("nan"));
  CHECK_THROWS_AS(w.step(infinite), moreau::error);
}

TEST_CASE("bad theta, friction, restitution and solver parameters are refused", "[scene][bad_input]") {
  CHECK_THROWS_WITH(W({.integrator = {.theta = 0.4}}), Contains("theta must lie in [0.5, 1] (got 0.4)"));
  CHECK_THROWS_WITH(W({.integrator = {.theta = 1.5}}), Contains("theta") && Contains("1.5"));
  CHECK_THROWS_WITH(W({.contact_law = {.friction = -0.1}}), Contains("friction must be finite and >= 0 (got -0.1)"));
  CHECK_THROWS_WITH(W({.contact_law = {.restitution = 1.2}}), Contains("restitution must lie in [0, 1] (got 1.2)"));
  CHECK_THROWS_WITH(W({.contact_law = {.restitution = -0.5}}), Contains("restitution") && Contains("-0.5"));
  CHECK_THROWS_WITH(W({.solver = {.tolerance = 0}}), Contains("solver tolerance must be finite and > 0 (got 0)"));
  CHECK_THROWS_WITH(W({.solver = {.relaxation = 2.5}}), Contains("relaxation") && Contains("2.5"));
  CHECK_THROWS_WITH(W({.contact_law = {.recovery_speed = -0.1}}),
                    Contains("overlap recovery_speed must be finite and >= 0 (got -0.1)"));
  CHECK_THROWS_WITH(W({.contact_law = {.recovery_speed = not_a_number}}), Contains("recovery_speed") && Contains("nan"));
  CHECK_THROWS_WITH(W({.contact_law = {.bounce_speed = -2}}), Contains("bounce_speed must be finite and >= 0 (got -2)"));
  CHECK_THROWS_WITH(W({.gravity = {0, not_a_number, 0}}), Contains("gravity must be finite"));
  W w;
  const auto m = w.add_material({.density = 1000});
  CHECK_THROWS_WITH(w.set_interaction(m, m, {.friction = -1, .restitution = 0}), Contains("friction") && Contains("-1"));
  CHECK_THROWS_WITH(w.set_interaction(m, m, {.friction = 0.3, .restitution = 2}), Contains("restitution") && Contains("2"));
}

TEST_CASE("NaN or infinite state at step start is refused, naming the body", "[scene][bad_input]") {
  W w;
  const auto m = w.add_material({.density = 1000});
  CHECK_THROWS_WITH(w.add_body({0.01}, {.position = {not_a_number, 0, 0}, .material = m}), Contains("position must be finite"));
  CHECK_THROWS_WITH(w.add_body({0.01}, {.velocity = {0, infinite, 0}, .material = m}), Contains("velocity must be finite"));
  w.add_body({0.01}, {.material = m});
  const auto id = w.add_body({0.01}, {.position = {1, 0, 0}, .material = m});
  w.bodies().position[1].x() = not_a_number;
  CHECK_THROWS_WITH(w.step(1e-3), Contains("position of body id " + std::to_string(id) + " is not finite"));
  w.bodies().position[1].x() = 1;
  w.bodies().velocity[0].z() = -infinite;
  CHECK_THROWS_WITH(w.step(1e-3), Contains("velocity of body id 0 is not finite"));
}

TEST_CASE("a sphere larger than its cylinder and bad walls are refused", "[scene][bad_input]") {
  W w;
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = 0.001, .length = 0.01}, m);
  CHECK_THROWS_WITH(w.add_body({0.002}, {.position = {0, 0, 0.005}, .material = m}),
                    Contains("smaller than the radius of the cylinder") && Contains("0.002"));
  w.add_body({0.002}, {.position = {0, 0, 0.05}, .material = m});  // outside the tube: fine
  CHECK_THROWS_WITH(w.add(boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = 0.001,
                                                        .length = 0.1}, m),
                    Contains("smaller than the radius of the cylinder"));
  CHECK_THROWS_WITH(w.add(boundaries::cylinder<double>{.radius = -1, .length = 1}, m),
                    Contains("cylinder radius must be finite and > 0 (got -1)"));
  CHECK_THROWS_WITH(w.add(boundaries::plane<double>{.normal = {0, 0, 0}}, m), Contains("plane normal"));
}

// The step guard: a displacement of more than half the smallest radius per step is refused.
TEST_CASE("the step guard refuses a step that would move a body more than allowed", "[scene][bad_input]") {
  W w;
  const auto m = w.add_material({.density = 1000});
  w.add_body({0.001}, {.velocity = {0, 0, -100}, .material = m});
  CHECK_THROWS_WITH(w.step(1e-5), Contains("time step too large") && Contains("(got 1"));
  CHECK_NOTHROW(w.step(4e-6));
}
