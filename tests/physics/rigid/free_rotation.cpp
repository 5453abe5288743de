// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <moreau/integrators/free_rotation.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>

using namespace moreau;

namespace {
// Principal moments [kg m²] of a 1 × 2 × 3 cm box of density 1000, from its polyhedron.
vec3<double> box_moments(double a, double b, double c) {
  const auto box = shapes::box(a, b, c);
  return 1000.0 * box.volume() * box.principal_moments();
}
}  // namespace

// The tennis-racket (Dzhanibekov) effect: a box spun about its intermediate axis with a
// 1e-3 perturbation flips that axis over and back, again and again, while the energy and
// the world angular momentum stay constant. 10 000 steps of 10 ms, ω = 1 rad/s.
TEST_CASE("free asymmetric body: intermediate-axis flips, energy and angular momentum conserved", "[rigid][physics]") {
  const vec3<double> inertia = box_moments(0.01, 0.02, 0.03);
  int intermediate = 0;  // the axis whose moment is neither the smallest nor the largest
  for (int k = 0; k < 3; ++k)
    if (inertia[k] != inertia.minCoeff() && inertia[k] != inertia.maxCoeff()) intermediate = k;
  vec3<double> omega = vec3<double>::Constant(1e-3);
  omega[intermediate] = 1.0;
  integrators::rigid_rotation_state<double> s{.body_momentum = inertia.cwiseProduct(omega)};
  const double energy0 = integrators::rotational_energy(s, inertia);
  const vec3<double> l0 = integrators::world_angular_momentum(s);
  const vec3<double> axis = vec3<double>::Unit(intermediate);
  double worst_energy = 0, worst_momentum = 0;
  int flips = 0;
  double previous_sign = 1;
  for (int step = 0; step < 10000; ++step) {
    const auto r = integrators::rotate_rigid_body(s, inertia, 0.01);
    REQUIRE(r.residual <= 1e-14);
    worst_energy = std::max(worst_energy, std::abs(integrators::rotational_energy(s, inertia) / energy0 - 1));
    worst_momentum = std::max(worst_momentum, (integrators::world_angular_momentum(s) - l0).norm() / l0.norm());
    // The intermediate axis in the world frame against L: +1 at the start, −1 once flipped.
    const double along = (s.orientation * axis).dot(l0.normalized());
    if (std::abs(along) > 0.99 && (along > 0 ? 1.0 : -1.0) != previous_sign) {
      ++flips;
      previous_sign = -previous_sign;
    }
  }
  CAPTURE(worst_energy, worst_momentum, flips);
  CHECK(worst_energy < 1e-6);      // the bound; the midpoint rule keeps it to round-off
  CHECK(worst_energy < 1e-12);
  CHECK(worst_momentum < 1e-12);
  CHECK(flips >= 3);               // ≈ 29 s between flips for this box and perturbation
  CHECK(std::abs(s.orientation.norm() - 1) < 1e-14);
}

// A symmetric top (square cross-section, I₁ = I₂ ≠ I₃) has a closed form: in the body frame
// (ω₁, ω₂) turns about the symmetry axis at Ω = ω₃ (I₃ − I₁)/I₁ while ω₃ stays; a wrong sign
// of the gyroscopic term turns it the other way (error ≈ 2 sin Ωt). The midpoint
// rule is second order: the error at t = 20 s falls by 4 when h halves.
TEST_CASE("symmetric top: body-frame precession matches the closed form at second order", "[rigid][physics]") {
  const vec3<double> inertia = box_moments(0.01, 0.01, 0.03);
  int axis3 = 0;  // the symmetry axis: the moment that differs from the other two
  for (int k = 0; k < 3; ++k)
    if (std::abs(inertia[k] - inertia[(k + 1) % 3]) > 1e-9 * inertia.maxCoeff() &&
        std::abs(inertia[k] - inertia[(k + 2) % 3]) > 1e-9 * inertia.maxCoeff())
      axis3 = k;
  const int axis1 = (axis3 + 1) % 3, axis2 = (axis3 + 2) % 3;
  REQUIRE(inertia[axis1] == Approx(inertia[axis2]).epsilon(1e-12));
  const double w3 = 2.0, w1 = 0.5, t_end = 20.0;
  const double precession = w3 * (inertia[axis3] - inertia[axis1]) / inertia[axis1];
  const auto error_at = [&](double h) {
    vec3<double> omega = vec3<double>::Zero();
    omega[axis3] = w3;
    omega[axis1] = w1;
    integrators::rigid_rotation_state<double> s{.body_momentum = inertia.cwiseProduct(omega)};
    const int steps = int(std::lround(t_end / h));
    for (int k = 0; k < steps; ++k) (void)integrators::rotate_rigid_body(s, inertia, h);
    const vec3<double> w = s.body_momentum.cwiseQuotient(inertia);
    // Π̇ = Π × ω gives ω̇₁ = −Ω ω₂, ω̇₂ = Ω ω₁ (axes 1, 2, 3 cyclic): ω₁ + iω₂ = w1 e^{iΩt}.
    const double c = std::cos(precession * t_end), sn = std::sin(precession * t_end);
    const double exact1 = w1 * c, exact2 = w1 * sn;
    CHECK(w[axis3] == Approx(w3).epsilon(1e-13));
    return std::hypot(w[axis1] - exact1, w[axis2] - exact2) / w1;
  };
  const double coarse = error_at(2e-3), fine = error_at(1e-3);
  CAPTURE(coarse, fine, precession);
  CHECK(fine < 1e-4);
  CHECK(std::log2(coarse / fine) == Approx(2.0).margin(0.3));
}

TEST_CASE("rigid rotation refuses a bad inertia or a too large step", "[rigid][bad_input]") {
  integrators::rigid_rotation_state<double> s{.body_momentum = {0, 0, 1}};
  CHECK_THROWS_WITH(integrators::rotate_rigid_body(s, vec3<double>(1, -1, 1), 1e-3),
                    Catch::Matchers::Contains("principal moments of inertia must be finite and > 0"));
  CHECK_THROWS_WITH(integrators::rotate_rigid_body(s, vec3<double>(1, 1, 1), 0.0),
                    Catch::Matchers::Contains("h must be finite and > 0"));
  CHECK_THROWS_WITH(integrators::rotate_rigid_body(s, vec3<double>(1, 1, 1), 1.0),
                    Catch::Matchers::Contains("step too large for the rotation"));
}
