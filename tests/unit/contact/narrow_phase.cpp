// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/boundaries.hpp>
#include <moreau/contact/detection/sphere_contacts.hpp>
#include <moreau/core/random.hpp>

using namespace moreau;

// Sphere–sphere: gap = |x_a − x_b| − r_a − r_b, unit normal from b to a, symmetric under
// swapping a and b, and both lever arms reach the same contact point.
TEST_CASE("sphere-sphere narrow phase on random pairs", "[contact][narrow_phase]") {
  split_mix64 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const vec3<double> xa{rng.uniform(), rng.uniform(), rng.uniform()}, xb{rng.uniform(), rng.uniform(), rng.uniform()};
    const double ra = 0.1 + 0.4 * rng.uniform(), rb = 0.1 + 0.4 * rng.uniform();
    const auto ab = contact::collide_spheres(xa, ra, xb, rb, 0.0);
    const auto ba = contact::collide_spheres(xb, rb, xa, ra, 0.0);
    const double gap = (xa - xb).norm() - ra - rb;
    REQUIRE(ab.has_value() == (gap <= 0.0));
    REQUIRE(ba.has_value() == ab.has_value());
    if (!ab) continue;
    CHECK(ab->gap == Approx(gap).margin(1e-15));
    CHECK(ab->normal.norm() == Approx(1.0).epsilon(1e-15));
    CHECK((ab->normal + ba->normal).norm() < 1e-15);
    CHECK((xa - ab->lever_a * ab->normal - (xb + ab->lever_b * ab->normal)).norm() < 1e-14);
  }
  // Coincident centres: a deterministic unit normal and the full overlap as gap.
  const auto same = contact::collide_spheres(vec3<double>{0, 0, 0}, 1.0, vec3<double>{0, 0, 0}, 0.5, 0.0);
  REQUIRE(same);
  CHECK(same->gap == -1.5);
  CHECK(same->normal == vec3<double>::UnitZ());
}

// Sphere–plane: gap = (x − p)·n − r for any orientation.
TEST_CASE("sphere-plane narrow phase", "[contact][narrow_phase]") {
  const boundaries::plane<double> p = boundaries::plane<double>{{1, 2, 3}, {1, 1, 0}}.normalized();
  const vec3<double> x{2, 2.5, -7};
  const auto c = contact::collide_sphere_wall(x, 0.8, p, 1.0);
  REQUIRE(c);
  CHECK(c->gap == Approx((1.0 + 0.5) / std::sqrt(2.0) - 0.8).margin(1e-15));
  CHECK((c->normal - vec3<double>(1, 1, 0).normalized()).norm() < 1e-15);
  CHECK_FALSE(contact::collide_sphere_wall(vec3<double>{10, 10, 0}, 0.8, p, 1.0));
}

// Inner wall of a tube: a sphere inside touches when its distance to the axis exceeds
// R − r; the normal points to the axis; outside the axial extent, or outside the tube,
// nothing touches.
TEST_CASE("sphere-cylinder (inner wall) narrow phase", "[contact][narrow_phase]") {
  const boundaries::cylinder<double> tube =
      boundaries::cylinder<double>{{0, 0, -1}, {0, 0, 2}, 0.5, 1.0}.normalized();  // z ∈ [−1, 0]
  const double r = 0.1;
  const auto c = contact::collide_sphere_wall(vec3<double>{0.3, 0.3, -0.5}, r, tube, 0.0);
  REQUIRE(c);
  CHECK(c->gap == Approx(0.5 - std::sqrt(0.18) - r).margin(1e-15));
  CHECK((c->normal - vec3<double>(-1, -1, 0).normalized()).norm() < 1e-15);
  CHECK_FALSE(contact::collide_sphere_wall(vec3<double>{0.1, 0.0, -0.5}, r, tube, 0.0));  // well inside
  CHECK_FALSE(contact::collide_sphere_wall(vec3<double>{0.45, 0.0, 0.2}, r, tube, 0.0));  // past the exit
  CHECK_FALSE(contact::collide_sphere_wall(vec3<double>{0.45, 0.0, -1.2}, r, tube, 0.0)); // before the inlet
  CHECK_FALSE(contact::collide_sphere_wall(vec3<double>{0.7, 0.0, -0.5}, r, tube, 0.0));  // beside the tube, outside
  // Exactly touching the wall: gap 0 (binary fractions).
  const auto touching = contact::collide_sphere_wall(vec3<double>{0.375, 0.0, -0.5}, 0.125, tube, 0.0);
  REQUIRE(touching);
  CHECK(touching->gap == 0.0);
  // Exactly on the axis: distance R, a unit radial normal.
  CHECK(tube.signed_distance(vec3<double>{0, 0, -0.5}) == 0.5);
  CHECK(std::abs(tube.normal_at(vec3<double>{0, 0, -0.5}).dot(tube.axis)) < 1e-15);
}
