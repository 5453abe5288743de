// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <moreau/boundaries/cylinder.hpp>
#include <moreau/boundaries/plane.hpp>
#include <moreau/contact/detection/polyhedron_contacts.hpp>
#include <moreau/core/random.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include "../random_geometry.hpp"

using namespace moreau;
using test::random_rotation;
using test::random_unit;
using poly = shapes::convex_polyhedron<double>;
using pose = contact::rigid_pose<double>;

namespace {

vec3<double> to_world(const pose& p, const vec3<double>& x) { return p.position + p.orientation * x; }
vec3<double> to_body(const pose& p, const vec3<double>& x) { return p.orientation.conjugate() * (x - p.position); }
double min_gap(const contact::contact_manifold<double>& m) {
  double g = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m.point_count; ++i) g = std::min(g, m.points[i].gap);
  return g;
}
// Support height h(u) = max over world vertices of u·x.
double height(const poly& p, const pose& q, const vec3<double>& u) {
  return u.dot(to_world(q, p.support(q.orientation.conjugate() * u)));
}

}  // namespace

// A unit cube resting flat on z = 0: exactly its 4 bottom corners, gap 0, normal +z.
TEST_CASE("cube resting flat on a plane gives 4 points at gap 0", "[contact][polyhedron]") {
  const poly c = shapes::cube(1.0);
  const boundaries::plane<double> floor{};
  const auto m = contact::collide_polyhedron_plane(c, pose{{0.3, -2, 0.5}, quat<double>::Identity()}, floor, 1e-3);
  REQUIRE(m);
  REQUIRE(m->point_count == 4);
  CHECK(m->normal == vec3<double>::UnitZ());
  for (int i = 0; i < 4; ++i) {
    CHECK(m->points[i].gap == 0.0);
    CHECK(m->points[i].position.z() == 0.0);
    CHECK(std::abs(std::abs(m->points[i].position.x() - 0.3) - 0.5) == 0.0);
  }
  // a large alert reaching every vertex keeps all 8 (they fit the manifold): 4 at gap 0, 4 at 1
  const auto all = contact::collide_polyhedron_plane(c, pose{{0, 0, 0.5}, quat<double>::Identity()}, floor, 10.0);
  REQUIRE(all->point_count == 8);
  int touching = 0;
  for (int i = 0; i < 8; ++i) touching += all->points[i].gap == 0.0;
  CHECK(touching == 4);
  CHECK_FALSE(contact::collide_polyhedron_plane(c, pose{{0, 0, 0.6}, quat<double>::Identity()}, floor, 0.05));
}

// A cube tilted by 30° about x, resting on its edge: the two edge vertices, gap ≈ 0.
TEST_CASE("cube tilted on an edge gives 2 points", "[contact][polyhedron]") {
  const poly c = shapes::cube(1.0);
  const quat<double> q(Eigen::AngleAxis<double>(math::pi<double> / 6, vec3<double>::UnitX()));
  const double lowest = height(c, pose{vec3<double>::Zero(), q}, -vec3<double>::UnitZ());
  const pose p{{0, 0, lowest}, q};
  const auto m = contact::collide_polyhedron_plane(c, p, boundaries::plane<double>{}, 1e-6);
  REQUIRE(m);
  CHECK(m->point_count == 2);
  for (int i = 0; i < m->point_count; ++i) CHECK(std::abs(m->points[i].gap) < 1e-15);
  // the same cube on another cube (face of b up): edge on face, 2 points
  const pose base{{0, 0, -0.5}, quat<double>::Identity()};
  const auto mm = contact::collide_polyhedra(c, p, c, base, 1e-6);
  REQUIRE(mm);
  CHECK(mm->point_count == 2);
  CHECK((mm->normal - vec3<double>::UnitZ()).norm() < 1e-12);
  for (int i = 0; i < mm->point_count; ++i) CHECK(std::abs(mm->points[i].gap) < 1e-12);
}

// Face–face stacks: a cube on a bigger box gives its 4 bottom corners; a cube turned 45° on a
// cube clips to an octagon, all 8 corners kept.
TEST_CASE("stacked polyhedra give a persistent 4-point face manifold", "[contact][polyhedron]") {
  const poly c = shapes::cube(1.0), slab = shapes::box(4.0, 4.0, 1.0);
  const pose top{{0.2, 0.1, 1.0}, quat<double>::Identity()}, bottom{{0, 0, 0}, quat<double>::Identity()};
  const auto m = contact::collide_polyhedra(c, top, slab, bottom, 1e-3);
  REQUIRE(m);
  REQUIRE(m->point_count == 4);
  CHECK(m->normal == vec3<double>::UnitZ());
  for (int i = 0; i < 4; ++i) {
    CHECK(std::abs(m->points[i].gap) < 1e-15);
    CHECK(std::abs(m->points[i].position.z() - 0.5) < 1e-15);
  }
  // the same call twice gives identical points (nothing depends on history)
  const auto again = contact::collide_polyhedra(c, top, slab, bottom, 1e-3);
  for (int i = 0; i < 4; ++i) CHECK(again->points[i].position == m->points[i].position);
  const pose turned{{0, 0, 1.0 - 1e-4}, quat<double>(Eigen::AngleAxis<double>(math::pi<double> / 4, vec3<double>::UnitZ()))};
  const auto oct = contact::collide_polyhedra(c, turned, c, bottom, 1e-3);
  REQUIRE(oct);
  CHECK(oct->point_count == 8);
  for (int i = 0; i < 8; ++i) CHECK(oct->points[i].gap == Approx(-1e-4).margin(1e-12));
}

// Polyhedron–plane on random poses: the manifold's least gap is the least signed distance of
// the vertices (independent scan); the normal is the wall's; every point is within the alert.
TEST_CASE("polyhedron-plane gap agrees with the vertex scan on random poses", "[contact][polyhedron]") {
  split_mix64 rng(17);
  const poly g = shapes::random_grain<double>({.vertex_count = 16}, 3);
  const boundaries::plane<double> wall{{0, 0, 0.1}, vec3<double>(0.2, -0.1, 1).normalized()};
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const pose p{{rng.uniform(), rng.uniform(), 0.1 + 1.2 * rng.uniform() - 0.3}, random_rotation(rng)};
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& v : g.vertices()) lowest = std::min(lowest, wall.signed_distance(to_world(p, v)));
    const auto m = contact::collide_polyhedron_plane(g, p, wall, 0.05);
    REQUIRE(m.has_value() == (lowest <= 0.05));
    if (!m) continue;
    ++hits;
    CHECK(min_gap(*m) == Approx(lowest).margin(1e-14));
    CHECK((m->normal - wall.normal).norm() < 1e-15);
    CHECK(m->point_count >= 1);
    CHECK(m->point_count <= contact::manifold_capacity);
    for (int i = 0; i < m->point_count; ++i) {
      CHECK(m->points[i].gap <= 0.05);
      const vec3<double> on_a = m->points[i].position + m->points[i].gap / 2 * m->normal;
      CHECK(std::abs(g.plane_distance(to_body(p, on_a))) < 1e-12);
      CHECK(std::abs(wall.signed_distance(m->points[i].position - m->points[i].gap / 2 * m->normal)) < 1e-12);
    }
  }
  CHECK(hits > 500);
}

// Polyhedron–polyhedron on random poses near touching: the gap sign agrees with a brute-force
// separating-axis search over 1 000 random directions, sep(u) = min_b u·x − max_a u·x (a lower
// bound of the signed distance, so sep > 0 proves separation and the exact SAT depth of an
// overlap can only exceed it); the normal is unit; swapping a and b flips it; every point's
// two surface points lie on a's and b's surfaces.
TEST_CASE("polyhedron-polyhedron gap sign, normal and surfaces on random poses", "[contact][polyhedron]") {
  split_mix64 rng(123);
  std::vector<poly> grains;
  for (int k = 0; k < 6; ++k)
    grains.push_back(shapes::random_grain<double>({.vertex_count = 6 + 4 * k, .equivalent_diameter = 1.0}, 100 + k));
  grains.push_back(shapes::cube(0.8));
  grains.push_back(shapes::regular_tetrahedron(1.2));
  std::vector<vec3<double>> dirs;
  for (int k = 0; k < 1000; ++k) dirs.push_back(random_unit(rng));
  int separated = 0, overlapping = 0;
  for (int k = 0; k < 2000; ++k) {
    const poly& a = grains[rng.below(grains.size())];
    const poly& b = grains[rng.below(grains.size())];
    const pose pa{vec3<double>::Zero(), random_rotation(rng)};
    pose pb{vec3<double>::Zero(), random_rotation(rng)};
    const vec3<double> u = random_unit(rng);
    pb.position = u * (height(a, pa, u) + height(b, pb, -u) + 0.1 * (2 * rng.uniform() - 1));
    const double alert = 0.2;
    const auto ab = contact::collide_polyhedra(a, pa, b, pb, alert);
    const auto ba = contact::collide_polyhedra(b, pb, a, pa, alert);
    REQUIRE(ab.has_value() == ba.has_value());
    double brute = -std::numeric_limits<double>::infinity();
    for (const auto& d : dirs) brute = std::max(brute, -height(b, pb, -d) - height(a, pa, d));
    if (!ab) {
      CHECK(brute > -1e-12);  // nullopt means some axis separates by > alert
      continue;
    }
    const double gap = min_gap(*ab);
    if (brute > 1e-9) {
      ++separated;
      CHECK(gap > 0);
    }
    if (gap < -1e-9) {
      ++overlapping;
      CHECK(brute <= gap + 1e-9);
    }
    CHECK(std::abs(ab->normal.norm() - 1) < 1e-12);
    CHECK((ab->normal + ba->normal).norm() < 1e-6);
    CHECK(std::abs(min_gap(*ba) - gap) < 1e-6);
    CHECK(ab->point_count >= 1);
    CHECK(ab->point_count <= contact::manifold_capacity);
    for (int i = 0; i < ab->point_count; ++i) {
      const auto& pt = ab->points[i];
      CHECK(std::isfinite(pt.gap));
      CHECK(pt.gap <= alert);
      // (a separated pair reported by one point carries the SAT lower bound of its distance,
      // not a closest-point pair: see the header; every other point is exact)
      if (ab->point_count == 1 && pt.gap > 0) continue;
      const vec3<double> on_a = pt.position + pt.gap / 2 * ab->normal, on_b = pt.position - pt.gap / 2 * ab->normal;
      CHECK(std::abs(a.plane_distance(to_body(pa, on_a))) < 1e-9);
      CHECK(std::abs(b.plane_distance(to_body(pb, on_b))) < 1e-9);
    }
  }
  CHECK(separated > 200);
  CHECK(overlapping > 200);
}

// Polyhedron–sphere: the polyhedron point q = position + g/2 n is the Euclidean projection of
// the centre c (q on the surface and (c − q)·(v − q) ≤ 0 for every vertex v), ‖q − c‖ = r + g
// outside; a centre inside gets the nearest face and g = −depth − r.
TEST_CASE("polyhedron-sphere closest point is the exact projection", "[contact][polyhedron]") {
  split_mix64 rng(77);
  const poly g = shapes::random_grain<double>({.vertex_count = 14}, 9);
  int outside = 0, inside = 0;
  for (int k = 0; k < 3000; ++k) {
    const pose p{{0.1, -0.2, 0.3}, random_rotation(rng)};
    const vec3<double> c = p.position + random_unit(rng) * (1.2 * rng.uniform() * g.bounding_radius());
    const double r = 0.05 + 0.2 * rng.uniform();
    const auto m = contact::collide_polyhedron_sphere(g, p, c, r, 10.0);
    REQUIRE(m);
    REQUIRE(m->point_count == 1);
    CHECK(std::abs(m->normal.norm() - 1) < 1e-12);
    const auto& pt = m->points[0];
    const vec3<double> q = to_body(p, pt.position + pt.gap / 2 * m->normal), cb = to_body(p, c);
    CHECK(std::abs(g.plane_distance(q)) < 1e-12);
    CHECK((pt.position - pt.gap / 2 * m->normal - c).norm() == Approx(r).epsilon(1e-12));
    const auto swapped = contact::collide_sphere_polyhedron(c, r, g, p, 10.0);
    REQUIRE(swapped);
    CHECK(swapped->normal == -m->normal);
    CHECK(swapped->points[0].gap == pt.gap);
    const double depth = g.plane_distance(cb);
    if (depth > 0) {
      ++outside;
      CHECK((q - cb).norm() == Approx(r + pt.gap).epsilon(1e-12));
      for (const auto& v : g.vertices()) CHECK((cb - q).dot(v - q) <= 1e-12);
      CHECK(pt.gap > -r);
    } else {
      ++inside;
      CHECK(pt.gap == Approx(depth - r).epsilon(1e-12));
    }
  }
  CHECK(outside > 300);
  CHECK(inside > 300);
}

// Polyhedron in a tube (centroid inside): the least gap is R − the largest radial distance of
// the vertices inside the axial extent, negative through the wall; the normal points towards
// the axis. A centroid outside the tube is free.
TEST_CASE("polyhedron-cylinder inner wall gaps", "[contact][polyhedron]") {
  split_mix64 rng(5);
  const poly g = shapes::random_grain<double>({.vertex_count = 10, .equivalent_diameter = 0.2}, 21);
  const boundaries::cylinder<double> tube{{0, 0, 0}, vec3<double>::UnitZ(), 1.0, 5.0};
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const double rad = 0.7 + 0.3 * rng.uniform(), phi = 2 * math::pi<double> * rng.uniform();
    const pose p{{rad * std::cos(phi), rad * std::sin(phi), 0.5 + 4 * rng.uniform()}, random_rotation(rng)};
    double deepest = std::numeric_limits<double>::infinity();
    for (const auto& v : g.vertices()) {
      const vec3<double> x = to_world(p, v);
      if (x.z() >= 0 && x.z() <= 5) deepest = std::min(deepest, 1.0 - std::hypot(x.x(), x.y()));
    }
    const auto m = contact::collide_polyhedron_cylinder(g, p, tube, 0.01);
    REQUIRE(m.has_value() == (deepest <= 0.01));
    if (!m) continue;
    ++hits;
    CHECK(min_gap(*m) == Approx(deepest).margin(1e-14));
    CHECK(std::abs(m->normal.norm() - 1) < 1e-12);
    CHECK(std::abs(m->normal.z()) < 1e-12);
    CHECK(m->normal.dot(vec3<double>(p.position.x(), p.position.y(), 0)) < 0);
  }
  CHECK(hits > 100);
  CHECK_FALSE(contact::collide_polyhedron_cylinder(g, pose{{1.05, 0, 1}, quat<double>::Identity()}, tube, 0.01));
}

// Persistence: a resting cube perturbed by a 1e-9 rad tilt and a 1e-12 m shift keeps the same
// 4 corners (on a plane and on a box), so the manifold does not flicker while it settles; the
// float instantiation gives the same 4 points.
TEST_CASE("resting face manifold is stable under tiny perturbations", "[contact][polyhedron]") {
  const poly c = shapes::cube(1.0), slab = shapes::box(3.0, 3.0, 1.0);
  const pose base{{0, 0, -0.5}, quat<double>::Identity()};
  split_mix64 rng(8);
  for (int k = 0; k < 200; ++k) {
    const quat<double> tilt(Eigen::AngleAxis<double>(1e-9 * rng.uniform(), random_unit(rng)));
    const pose p{{1e-12 * rng.uniform(), 0, 0.5 + 1e-12 * (2 * rng.uniform() - 1)}, tilt};
    const auto on_plane = contact::collide_polyhedron_plane(c, p, boundaries::plane<double>{}, 1e-6);
    const auto on_box = contact::collide_polyhedra(c, p, slab, base, 1e-6);
    REQUIRE(on_plane);
    REQUIRE(on_box);
    CHECK(on_plane->point_count == 4);
    CHECK(on_box->point_count == 4);
    for (int i = 0; i < 4; ++i) {
      CHECK(std::abs(on_plane->points[i].gap) < 1e-8);
      CHECK(std::abs(on_box->points[i].gap) < 1e-8);
      CHECK(std::abs(std::abs(on_box->points[i].position.x()) - 0.5) < 1e-8);
      CHECK(std::abs(std::abs(on_box->points[i].position.y()) - 0.5) < 1e-8);
    }
  }
  const auto cf = shapes::cube(1.0f);
  const auto mf = contact::collide_polyhedron_plane(cf, contact::rigid_pose<float>{{0, 0, 0.5f}, quat<float>::Identity()},
                                                    boundaries::plane<float>{}, 1e-3f);
  REQUIRE(mf);
  CHECK(mf->point_count == 4);
  CHECK(mf->points[0].gap == 0.0f);
}
