// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/random.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include "../random_geometry.hpp"

using namespace moreau;
using test::random_rotation;
using test::random_unit;
using poly = shapes::convex_polyhedron<double>;

namespace {


double rel(double x, double ref) { return std::abs(x - ref) / std::abs(ref); }

// The independent volume of the divergence theorem on the surface: V = 1/3 Σ_f A_f d_f.
double surface_volume(const poly& p) {
  double v = 0;
  for (const auto& f : p.faces()) {
    vec3<double> s = vec3<double>::Zero();
    for (std::size_t i = 0; i < f.vertices.size(); ++i)
      s += p.vertices()[f.vertices[i]].cross(p.vertices()[f.vertices[(i + 1) % f.vertices.size()]]);
    v += 0.5 * s.norm() * f.offset / 3;
  }
  return v;
}

}  // namespace

// A unit cube: V = 1, I = m/6 about every centre axis, 8 vertices, 12 edges, 6 square faces.
TEST_CASE("unit cube mass properties are exact", "[shapes][polyhedron]") {
  const poly c = shapes::cube(1.0);
  CHECK(rel(c.volume(), 1.0) < 1e-12);
  for (int k = 0; k < 3; ++k) CHECK(rel(c.principal_moments()[k], 1.0 / 6) < 1e-12);
  CHECK((c.unit_inertia() - mat3<double>::Identity() / 6).norm() < 1e-14);
  CHECK(c.vertex_count() == 8);
  CHECK(c.edge_count() == 12);
  CHECK(c.face_count() == 6);
  CHECK(rel(c.bounding_radius(), std::sqrt(3.0) / 2) < 1e-14);
  CHECK((c.support({1, 1, 1}) - vec3<double>(0.5, 0.5, 0.5)).norm() == 0.0);
  CHECK(c.principal_rotation() == mat3<double>::Identity());
  CHECK(c.centroid_offset() == vec3<double>::Zero());
  for (const auto& f : c.faces()) CHECK(f.offset == Approx(0.5).epsilon(1e-15));
}

// Boxes: I_x = m (b² + c²)/12 etc.; regular tetrahedron I = m a²/20, V = a³/(6√2);
// regular octahedron I = m a²/10, V = √2 a³/3.
TEST_CASE("box, tetrahedron and octahedron match closed forms", "[shapes][polyhedron]") {
  const double a = 0.3, b = 1.7, c = 2.9;
  const poly bx = shapes::box(a, b, c);
  CHECK(rel(bx.volume(), a * b * c) < 1e-12);
  CHECK(rel(bx.principal_moments()[0], (b * b + c * c) / 12) < 1e-12);
  CHECK(rel(bx.principal_moments()[1], (a * a + c * c) / 12) < 1e-12);
  CHECK(rel(bx.principal_moments()[2], (a * a + b * b) / 12) < 1e-12);
  const double e = 0.7;
  const poly t = shapes::regular_tetrahedron(e);
  CHECK(rel(t.volume(), e * e * e / (6 * std::sqrt(2.0))) < 1e-12);
  for (int k = 0; k < 3; ++k) CHECK(rel(t.principal_moments()[k], e * e / 20) < 1e-12);
  CHECK(t.face_count() == 4);
  CHECK(t.edge_count() == 6);
  const poly o = shapes::octahedron(e);
  CHECK(rel(o.volume(), std::sqrt(2.0) * e * e * e / 3) < 1e-12);
  for (int k = 0; k < 3; ++k) CHECK(rel(o.principal_moments()[k], e * e / 10) < 1e-12);
  CHECK(o.face_count() == 8);
  CHECK(o.edge_count() == 12);
  // by volume
  CHECK(rel(shapes::regular_tetrahedron(shapes::tetrahedron_edge_for_volume(2.0)).volume(), 2.0) < 1e-12);
  CHECK(rel(shapes::cube(shapes::cube_edge_for_volume(2.0)).volume(), 2.0) < 1e-12);
  CHECK(rel(shapes::octahedron(shapes::octahedron_edge_for_volume(2.0)).volume(), 2.0) < 1e-12);
  CHECK(rel(bx.scaled_to_volume(5.0).volume(), 5.0) < 1e-12);
}

// A box rotated and shifted arbitrarily, given as a point cloud: the hull recovers the volume,
// the principal moments, the centroid, and a rotation that maps the body frame back.
TEST_CASE("rotated shifted box cloud recovers centroid and principal axes", "[shapes][polyhedron]") {
  split_mix64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = 0.5 + rng.uniform(), b = 1.6 + rng.uniform(), c = 2.7 + rng.uniform();
    const quat<double> q = random_rotation(rng);
    const vec3<double> shift{rng.uniform() - 0.5, 3 * rng.uniform(), -2 * rng.uniform()};
    std::vector<vec3<double>> pts;
    for (int k = 0; k < 8; ++k) pts.push_back(shift + q * vec3<double>((k & 1 ? a : -a) / 2, (k & 2 ? b : -b) / 2, (k & 4 ? c : -c) / 2));
    const poly p(pts);
    REQUIRE(p.face_count() == 6);
    CHECK(rel(p.volume(), a * b * c) < 1e-12);
    // ascending moments: about the long axis (c) smallest
    CHECK(rel(p.principal_moments()[0], (a * a + b * b) / 12) < 1e-12);
    CHECK(rel(p.principal_moments()[1], (a * a + c * c) / 12) < 1e-12);
    CHECK(rel(p.principal_moments()[2], (b * b + c * c) / 12) < 1e-12);
    CHECK((p.centroid_offset() - shift).norm() < 1e-12);
    CHECK(std::abs(p.principal_rotation().determinant() - 1) < 1e-12);
    for (const auto& x : pts) {
      const vec3<double> body = p.principal_rotation().transpose() * (x - p.centroid_offset());
      double nearest = 1e9;
      for (const auto& v : p.vertices()) nearest = std::min(nearest, (v - body).norm());
      CHECK(nearest < 1e-12);
    }
  }
}

// Random hull: the tetrahedral-fan mass properties against the surface form of the divergence
// theorem (volume, to 1e-12) and a seeded Monte-Carlo integration (volume, centroid and
// inertia, 200 000 samples: standard error ≈ 0.3 %, checked to 1.5 %).
TEST_CASE("random hull mass properties against independent integrations", "[shapes][polyhedron]") {
  const poly g = shapes::random_grain<double>({.vertex_count = 30, .aspect_middle = 0.7, .aspect_short = 0.5}, 5);
  CHECK(rel(surface_volume(g), g.volume()) < 1e-12);
  split_mix64 rng(99);
  const double r = g.bounding_radius();
  const int n = 200000;
  int inside = 0;
  vec3<double> m1 = vec3<double>::Zero();
  mat3<double> m2 = mat3<double>::Zero();
  for (int k = 0; k < n; ++k) {
    const vec3<double> x{r * (2 * rng.uniform() - 1), r * (2 * rng.uniform() - 1), r * (2 * rng.uniform() - 1)};
    if (g.plane_distance(x) > 0) continue;
    ++inside;
    m1 += x;
    m2 += x.squaredNorm() * mat3<double>::Identity() - x * x.transpose();
  }
  const double vol = 8 * r * r * r * inside / n;
  CHECK(rel(vol, g.volume()) < 0.015);
  CHECK((m1 / inside).norm() < 0.015 * r);
  const mat3<double> j = m2 / inside;
  for (int k = 0; k < 3; ++k) CHECK(rel(j(k, k), g.principal_moments()[k]) < 0.015);
  CHECK(std::abs(j(0, 1)) < 0.015 * j.trace());
  CHECK(rel(g.equivalent_diameter(), 1.0) < 1e-12);
}

// Hull of random clouds: every input point is inside or on the hull, every vertex on or below
// every face plane (convex), and V − E + F = 2.
TEST_CASE("convex hull of random points contains them and has Euler characteristic 2", "[shapes][polyhedron]") {
  split_mix64 rng(2024);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<vec3<double>> pts;
    const int n = 10 + int(rng.below(300));
    for (int k = 0; k < n; ++k) {
      if (trial % 3 == 0) pts.emplace_back(rng.uniform(), rng.uniform(), rng.uniform());
      else if (trial % 3 == 1) pts.push_back(random_unit(rng) * (0.5 + 0.5 * rng.uniform()));
      else pts.push_back(vec3<double>(0.2, 1, 3).cwiseProduct(random_unit(rng)));
    }
    const poly h(pts);
    const long euler = long(h.vertex_count()) - long(h.edge_count()) + long(h.face_count());
    CHECK(euler == 2);
    const double tol = 1e-9 * h.bounding_radius();
    for (const auto& x : pts)
      CHECK(h.plane_distance(h.principal_rotation().transpose() * (x - h.centroid_offset())) <= tol);
    for (const auto& f : h.faces()) {
      CHECK(std::abs(f.normal.norm() - 1) < 1e-12);
      for (const auto& v : h.vertices()) CHECK(f.normal.dot(v) - f.offset <= tol);
    }
    CHECK(std::isfinite(h.volume()));
    CHECK(rel(surface_volume(h), h.volume()) < 1e-10);
  }
}

// Degenerate clouds: fewer than 4 points, collinear and flat sets throw moreau::error naming
// the count or thickness; duplicates and points on faces or edges are absorbed; a thin but
// valid sliver is kept with its exact volume.
TEST_CASE("degenerate point clouds", "[shapes][polyhedron]") {
  using Catch::Matchers::Contains;
  const std::vector<vec3<double>> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK_THROWS_WITH(poly(three), Contains("at least 4 points") && Contains("got 3"));
  std::vector<vec3<double>> flat;
  split_mix64 rng(4);
  for (int k = 0; k < 100; ++k) flat.emplace_back(rng.uniform(), rng.uniform(), 1e-14 * rng.uniform());
  CHECK_THROWS_WITH(poly(flat), Contains("coplanar") && Contains("thickness"));
  std::vector<vec3<double>> line;
  for (int k = 0; k < 10; ++k) line.emplace_back(k, 2.0 * k, 0);
  CHECK_THROWS_WITH(poly(line), Contains("collinear"));
  CHECK_THROWS_AS(poly(std::vector<vec3<double>>(5, vec3<double>(1, 2, 3))), moreau::error);
  CHECK_THROWS_AS(poly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}}), moreau::error);

  std::vector<vec3<double>> cloud;
  for (int rep = 0; rep < 3; ++rep)
    for (int k = 0; k < 8; ++k)
      cloud.emplace_back((k & 1) + rep * 1e-15, ((k >> 1) & 1), ((k >> 2) & 1) - rep * 1e-15);
  cloud.emplace_back(0.5, 0.5, 0.0);  // on a face
  cloud.emplace_back(0.5, 0.0, 0.0);  // on an edge
  cloud.emplace_back(0.3, 0.6, 0.2);  // inside
  const poly c(cloud);
  CHECK(c.vertex_count() == 8);
  CHECK(c.face_count() == 6);
  CHECK(c.edge_count() == 12);
  CHECK(rel(c.volume(), 1.0) < 1e-12);

  // a cubic lattice (many coplanar and collinear points): exactly a cube
  std::vector<vec3<double>> lattice;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) lattice.emplace_back(i, j, k);
  const poly lc(lattice);
  CHECK(lc.vertex_count() == 8);
  CHECK(lc.edge_count() == 12);
  CHECK(lc.face_count() == 6);
  CHECK(rel(lc.volume(), 64.0) < 1e-12);
  CHECK((lc.centroid_offset() - vec3<double>(2, 2, 2)).norm() == 0.0);
  // a 1e-9 m grain 1 km from the origin keeps its precision (hull built about its centre)
  std::vector<vec3<double>> far;
  for (int k = 0; k < 60; ++k) far.push_back(vec3<double>(1e3, 0, 0) + 1e-9 * vec3<double>(rng.uniform(), rng.uniform(), rng.uniform()));
  const poly fp(far);
  CHECK(long(fp.vertex_count()) - long(fp.edge_count()) + long(fp.face_count()) == 2);
  for (const auto& x : far) CHECK(fp.plane_distance(fp.principal_rotation().transpose() * (x - fp.centroid_offset())) < 1e-12);

  const double h = 1e-6;
  const poly sliver({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, h}});
  CHECK(rel(sliver.volume(), h / 6) < 1e-9);
  CHECK(std::isfinite(sliver.principal_moments().sum()));
  CHECK_THROWS_AS(poly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-13}}), moreau::error);
}

// Vertices + faces are validated: reversed (inward) faces, an open surface, a non-convex or a
// non-planar face throw; a valid mesh gives the same solid as the hull of its vertices.
TEST_CASE("vertices and faces constructor validates its input", "[shapes][polyhedron]") {
  using Catch::Matchers::Contains;
  const std::vector<vec3<double>> v{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const std::vector<std::vector<int>> f{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const poly t(v, f);
  CHECK(rel(t.volume(), poly(v).volume()) < 1e-12);
  std::vector<std::vector<int>> reversed = f;
  for (auto& loop : reversed) std::reverse(loop.begin(), loop.end());
  CHECK_THROWS_WITH(poly(v, reversed), Contains("counter-clockwise"));
  CHECK_THROWS_WITH(poly(v, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {0, 1, 2}}), Contains("directed edge"));
  CHECK_THROWS_AS(poly(v, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}}), moreau::error);
  CHECK_THROWS_WITH(poly(v, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 7}}), Contains("out of range"));
  // a dented octahedron: the top vertex pushed below the equator plane of its faces
  const double s = 1;
  const std::vector<vec3<double>> dent{{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, -0.2}, {0, 0, -s}};
  const std::vector<std::vector<int>> oct{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  CHECK_THROWS_AS(poly(dent, oct), moreau::error);
  // a non-planar quadrilateral face
  std::vector<vec3<double>> warped;
  for (int k = 0; k < 8; ++k) warped.emplace_back((k & 1) - 0.5, ((k >> 1) & 1) - 0.5, ((k >> 2) & 1) - 0.5);
  warped[7].z() += 0.1;
  CHECK_THROWS_WITH(poly(warped, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}),
                    Contains("not planar"));
}

// Garnet-like grains: reproducible from the seed, the requested vertex count and
// volume-equivalent diameter, inertia positive and ordered.
TEST_CASE("random grains are reproducible and sized by equivalent diameter", "[shapes][polyhedron]") {
  const shapes::grain_parameters<double> params{.vertex_count = 12, .aspect_middle = 0.8, .aspect_short = 0.5,
                                                .equivalent_diameter = 2e-4};
  const poly g1 = shapes::random_grain(params, 42), g2 = shapes::random_grain(params, 42), g3 = shapes::random_grain(params, 43);
  REQUIRE(g1.vertex_count() == g2.vertex_count());
  for (std::size_t i = 0; i < g1.vertex_count(); ++i) CHECK(g1.vertices()[i] == g2.vertices()[i]);
  CHECK(g1.vertex_count() == 12);
  CHECK(g1.vertices()[0] != g3.vertices()[0]);
  CHECK(rel(g1.equivalent_diameter(), 2e-4) < 1e-12);
  CHECK(g1.principal_moments()[0] > 0);
  CHECK(g1.principal_moments()[0] <= g1.principal_moments()[1]);
  CHECK(g1.principal_moments()[1] <= g1.principal_moments()[2]);
  CHECK_THROWS_AS(shapes::random_grain<double>({.vertex_count = 3}, 1), moreau::error);
  CHECK_THROWS_AS(shapes::random_grain<double>({.aspect_short = 0}, 1), moreau::error);
  CHECK_THROWS_AS(shapes::random_grain<double>({.equivalent_diameter = -1}, 1), moreau::error);
}

// Support map: hill-climbing the vertex graph from any start reaches the same height as the
// O(V) scan (a local maximum on a convex polytope is global); the vertex graph has 2E entries.
TEST_CASE("hill-climbing support equals the scan", "[shapes][polyhedron]") {
  split_mix64 rng(31);
  const poly g = shapes::random_grain<double>({.vertex_count = 50}, 8);
  CHECK(g.neighbours().size() == 2 * g.edge_count());
  for (int k = 0; k < 2000; ++k) {
    const vec3<double> d = random_unit(rng);
    const std::size_t start = rng.below(g.vertex_count());
    CHECK(g.vertices()[g.support_index_from(d, start)].dot(d) == g.support(d).dot(d));
  }
}

// Quickhull on 5 000 points all on the unit sphere: every point is a vertex, the surface is
// closed (V − E + F = 2) and triangulated (2E = 3F), and the volume is just below 4π/3.
TEST_CASE("hull of many points on a sphere keeps them all", "[shapes][polyhedron]") {
  split_mix64 rng(6);
  std::vector<vec3<double>> pts;
  for (int k = 0; k < 5000; ++k) pts.push_back(random_unit(rng));
  const poly h(pts);
  CHECK(h.vertex_count() == 5000);
  CHECK(long(h.vertex_count()) - long(h.edge_count()) + long(h.face_count()) == 2);
  CHECK(2 * h.edge_count() == 3 * h.face_count());
  CHECK(h.volume() < 4 * math::pi<double> / 3);
  CHECK(h.volume() > 0.99 * 4 * math::pi<double> / 3);
}
