// SPDX-License-Identifier: MIT
// Polyhedra in motion: free rotation in a world, and impacts of random grains (issue #5).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "polyhedra_support.hpp"

using namespace moreau;
using test::linear_momentum;
using test::mixed_config;
using test::polyhedra_config;

namespace {

// Σ x × m v + L_i about the origin, L_i = R I Rᵀ ω of each body.
template <class W> vec3<double> total_angular_momentum(const W& w) {
  vec3<double> l = vec3<double>::Zero();
  for (std::size_t i = 0; i < w.body_count(); ++i)
    l += w.bodies().position[i].cross(w.bodies().velocity[i] / w.bodies().inverse_mass[i]) + w.angular_momentum(i);
  return l;
}

}  // namespace

// The tennis-racket effect inside a world (no gravity, no walls): a 1 × 2 × 3 cm box spun
// about its intermediate axis flips it over and back while energy and angular momentum stay.
TEST_CASE("a free box in a world flips about its intermediate axis, conserving energy and angular momentum",
          "[rigid][polyhedra][rotation]") {
  world<polyhedra_config> w{{.gravity = {0, 0, 0}}};
  const auto m = w.add_material({.density = 1000});
  const auto box = shapes::box(0.01, 0.02, 0.03);
  const vec3<double> inertia = box.principal_moments();
  int intermediate = 0;
  for (int k = 0; k < 3; ++k)
    if (inertia[k] != inertia.minCoeff() && inertia[k] != inertia.maxCoeff()) intermediate = k;
  vec3<double> omega = vec3<double>::Constant(1e-3);
  omega[intermediate] = 1.0;
  const quat<double> start(Eigen::AngleAxisd(0.7, vec3<double>(1, 2, 3).normalized()));
  w.add_body(box, {.orientation = start, .angular_velocity = start * omega, .material = m});
  const double e0 = w.kinetic_energy();
  const vec3<double> l0 = w.angular_momentum(0);
  double energy_error = 0, momentum_error = 0, previous = 1;
  int flips = 0;
  for (int k = 0; k < 10000; ++k) {
    w.step(1e-2);
    energy_error = std::max(energy_error, std::abs(w.kinetic_energy() - e0) / e0);
    momentum_error = std::max(momentum_error, (w.angular_momentum(0) - l0).norm() / l0.norm());
    const double along = (w.bodies().orientation[0].conjugate() * w.bodies().angular_velocity[0])[intermediate];
    if (along * previous < 0) ++flips;
    previous = along;
  }
  CHECK(flips >= 2);
  CHECK(energy_error < 1e-6);
  CHECK(momentum_error < 1e-9);
  CHECK(w.bodies().position[0].norm() == 0.0);
}

// Random garnet-like grains thrown at each other in every pose (no gravity, μ = 0.5, e = 0):
// the contact impulses are equal and opposite at one shared point, so linear and angular
// momentum are conserved to round-off, and an inelastic frictional impact never creates energy.
TEST_CASE("impacts of random grains conserve momentum and never create energy", "[rigid][polyhedra][momentum]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    world<mixed_config> w{{.gravity = {0, 0, 0}, .contact_law = {.friction = 0.5},
                           .solver = {.tolerance = 1e-10, .sweeps_per_check = 5, .max_checks = 400}}};
    const auto m = w.add_material({.density = 3900});
    split_mix64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
    const auto random_orientation = [&] {
      return quat<double>(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
    };
    const double d = 3e-4;
    const auto grain = [&](std::uint64_t s) {
      return shapes::random_grain<double>({.vertex_count = 12 + int(s % 20), .aspect_middle = 0.8, .aspect_short = 0.6,
                                           .equivalent_diameter = d},
                                          s);
    };
    const vec3<double> offset(uniform(-0.3, 0.3) * d, uniform(-0.3, 0.3) * d, 0);
    w.add_body(grain(2 * seed), {.position = {0, 0, 0}, .orientation = random_orientation(),
                                 .velocity = {0, 0, 1}, .angular_velocity = {uniform(-1e3, 1e3), 0, uniform(-1e3, 1e3)},
                                 .material = m});
    if (seed % 4 == 0)
      w.add_body(shapes::sphere<double>{d / 2}, {.position = vec3<double>(0, 0, 1.5 * d) + offset, .velocity = {0, 0, -1},
                                                 .material = m});
    else
      w.add_body(grain(2 * seed + 1), {.position = vec3<double>(0, 0, 1.5 * d) + offset,
                                       .orientation = random_orientation(), .velocity = {0, 0, -1}, .material = m});
    const vec3<double> p0 = linear_momentum(w), l0 = total_angular_momentum(w);
    const double e0 = w.kinetic_energy();
    const double p_scale = 2 / w.bodies().inverse_mass[0], l_scale = p_scale * d;
    double max_energy = e0;
    std::size_t touched = 0;
    for (int k = 0; k < 400; ++k) {
      const auto& rep = w.step(5e-7);
      touched = std::max(touched, rep.contacts);
      max_energy = std::max(max_energy, w.kinetic_energy());
    }
    INFO("seed " << seed);
    CHECK(touched > 0);
    CHECK((linear_momentum(w) - p0).norm() < 1e-12 * p_scale);
    CHECK((total_angular_momentum(w) - l0).norm() < 1e-12 * l_scale);
    CHECK(max_energy <= e0 * (1 + 1e-9));
    CHECK(w.kinetic_energy() < e0);
  }
}
