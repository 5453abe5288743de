// SPDX-License-Identifier: MIT
// Geometric deposit of <moreau/particles/generation/deposit.hpp> (MODEL.md §2.1): no overlaps, three supports,
// packing fraction, reproducibility, dropped spheres, bad input.
// Timings: benchmarks/kernels/bench_deposit.cpp.
#include <moreau/particles/generation/deposit.hpp>
#include <moreau/particles/generation/size_distributions.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

using moreau::vec3;
using namespace moreau::generation;

std::vector<double> radii_from_diameters(const std::vector<double>& d) {
  std::vector<double> r(d.size());
  std::transform(d.begin(), d.end(), r.begin(), [](double x) { return 0.5 * x; });
  return r;
}

bool is_placed(const vec3<double>& c) { return !std::isnan(c.x()); }

// Largest overlap, relative to the radii involved, between any two spheres, a sphere and the
// floor, or a sphere and the wall (brute force, O(N²)). Negative: a gap everywhere.
double worst_overlap(const std::vector<double>& r, const deposit_result& res, double R) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const vec3<double>& ci = res.centres[i];
    if (!is_placed(ci)) continue;
    worst = std::max(worst, (r[i] - ci.z()) / r[i]);
    worst = std::max(worst, (std::hypot(ci.x(), ci.y()) + r[i] - R) / r[i]);
    for (std::size_t k = i + 1; k < r.size(); ++k) {
      if (!is_placed(res.centres[k])) continue;
      worst = std::max(worst, (r[i] + r[k] - (ci - res.centres[k]).norm()) / (r[i] + r[k]));
    }
  }
  return worst;
}

// Supports of sphere i at its placement: contacts (gap within 1e-9 relative) with the floor, the
// wall, and the spheres placed before it.
int support_count(const std::vector<double>& r, const deposit_result& res, double R, std::size_t i) {
  constexpr double rel = 1e-9;
  const vec3<double>& ci = res.centres[i];
  int n = 0;
  if (std::abs(ci.z() - r[i]) <= rel * r[i]) ++n;
  if (std::abs(std::hypot(ci.x(), ci.y()) - (R - r[i])) <= rel * r[i]) ++n;
  for (std::size_t k = 0; k < i; ++k) {
    if (!is_placed(res.centres[k])) continue;
    if (std::abs((ci - res.centres[k]).norm() - (r[i] + r[k])) <= rel * (r[i] + r[k])) ++n;
  }
  return n;
}

// Lowest valid centre height for sphere i over every 3-support vertex formed by the floor, the
// wall and the spheres placed before i (independent of the library's search; slow, O(i³)).
// +inf when there is none.
double brute_force_lowest(const std::vector<double>& radii, const deposit_result& res, double R, std::size_t i) {
  const double r = radii[i], rw = R - r, tol = 1e-9 * r;
  std::vector<vec3<double>> c;
  std::vector<double> rho;
  for (std::size_t k = 0; k < i; ++k)
    if (is_placed(res.centres[k])) {
      c.push_back(res.centres[k]);
      rho.push_back(radii[k] + r);
    }
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const vec3<double>& x) {
    if (!(x.z() >= r - tol) || std::hypot(x.x(), x.y()) > rw + tol) return;
    for (std::size_t k = 0; k < c.size(); ++k)
      if ((x - c[k]).norm() < rho[k] - tol) return;
    best = std::min(best, x.z());
  };
  // Two circles in the plane z = r: centres (a, b), radii sa, sb.
  auto plane_pair = [&](double ax, double ay, double sa, double bx, double by, double sb) {
    const double dx = bx - ax, dy = by - ay, d = std::hypot(dx, dy);
    if (d == 0.0 || d > sa + sb || d < std::abs(sa - sb)) return;
    const double t = (sa * sa - sb * sb + d * d) / (2 * d), h = std::sqrt(std::max(0.0, sa * sa - t * t));
    for (double sg : {-1.0, 1.0}) consider({ax + (t * dx - sg * h * dy) / d, ay + (t * dy + sg * h * dx) / d, r});
  };
  auto floor_circle = [&](std::size_t k) {
    const double dz = c[k].z() - r;
    return std::abs(dz) <= rho[k] ? std::sqrt(rho[k] * rho[k] - dz * dz) : -1.0;
  };
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double sj = floor_circle(j);
    if (sj >= 0) plane_pair(c[j].x(), c[j].y(), sj, 0.0, 0.0, rw);
    for (std::size_t k = j + 1; k < c.size(); ++k) {
      const double d = (c[k] - c[j]).norm();
      if (d > rho[j] + rho[k]) continue;
      const double sk = floor_circle(k);
      if (sj >= 0 && sk >= 0) plane_pair(c[j].x(), c[j].y(), sj, c[k].x(), c[k].y(), sk);
      // Sphere–sphere circle against the wall: 1500 angles, bisection on each sign change.
      const vec3<double> n = (c[k] - c[j]) / d;
      const double a = (rho[j] * rho[j] - rho[k] * rho[k] + d * d) / (2 * d), q2 = rho[j] * rho[j] - a * a;
      const vec3<double> m = c[j] + a * n;
      if (q2 > 0 && std::hypot(m.x(), m.y()) + std::sqrt(q2) >= rw && std::hypot(m.x(), m.y()) - std::sqrt(q2) <= rw) {
        const vec3<double> u = std::abs(n.z()) < 0.9 ? n.cross(vec3<double>::UnitZ()).normalized()
                                                     : n.cross(vec3<double>::UnitX()).normalized();
        const vec3<double> v = n.cross(u);
        const double q = std::sqrt(q2);
        auto pt = [&](double th) -> vec3<double> { return m + q * (std::cos(th) * u + std::sin(th) * v); };
        auto g = [&](double th) { const vec3<double> x = pt(th); return std::hypot(x.x(), x.y()) - rw; };
        constexpr int samples = 1500;
        for (int s = 0; s < samples; ++s) {
          double lo = 2 * moreau::math::pi<double> * s / samples, hi = 2 * moreau::math::pi<double> * (s + 1) / samples;
          if ((g(lo) < 0) == (g(hi) < 0)) continue;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            ((g(mid) < 0) == (g(lo) < 0) ? lo : hi) = mid;
          }
          consider(pt(0.5 * (lo + hi)));
        }
      }
      for (std::size_t l = k + 1; l < c.size(); ++l) {
        // Trilateration (see the library header for the frame).
        if ((c[l] - c[j]).norm() > rho[j] + rho[l] || (c[l] - c[k]).norm() > rho[k] + rho[l]) continue;
        const vec3<double> ex = (c[k] - c[j]) / d;
        const double ii = ex.dot(c[l] - c[j]);
        const vec3<double> perp = c[l] - c[j] - ii * ex;
        const double jj = perp.norm();
        if (jj < 1e-9 * d) continue;
        const vec3<double> ey = perp / jj, ez = ex.cross(ey);
        const double x = (rho[j] * rho[j] - rho[k] * rho[k] + d * d) / (2 * d);
        const double y = (rho[j] * rho[j] - rho[l] * rho[l] + ii * ii + jj * jj - 2 * ii * x) / (2 * jj);
        const double z2 = rho[j] * rho[j] - x * x - y * y;
        if (z2 < 0) continue;
        for (double sg : {-1.0, 1.0}) consider(c[j] + x * ex + y * ey + sg * std::sqrt(z2) * ez);
      }
    }
  }
  return best;
}

// Beads whose centre lies in the core region ρ < R − margin, margin < z < H − margin, times the
// bead volume, over the region's volume: the bulk packing fraction away from wall, floor and top.
double core_packing_fraction(const std::vector<double>& r, const deposit_result& res, double R, double margin) {
  const double top = res.bed_height - margin;
  double volume = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const vec3<double>& c = res.centres[i];
    if (!is_placed(c) || c.z() < margin || c.z() > top || std::hypot(c.x(), c.y()) > R - margin) continue;
    volume += 4.0 / 3.0 * moreau::math::pi<double> * r[i] * r[i] * r[i];
  }
  return volume / (moreau::math::pi<double> * (R - margin) * (R - margin) * (top - margin));
}

}  // namespace

TEST_CASE("deposit: the second sphere rests on floor, wall and the first", "[generation][deposit]") {
  // With one sphere on the floor the only 3-support vertex is floor + wall + sphere 1:
  // z = r, ρ = R − r, |c2 − c1| = 2r.
  const double r = 0.1e-3, R = 0.5e-3;
  const std::vector<double> radii{r, r};
  deposit_parameters p;
  p.cylinder_radius = R;
  const deposit_result res = deposit_in_cylinder(radii, p);
  REQUIRE(res.dropped.empty());
  // The first sphere is on the floor, inside the wall; it may not touch the wall (random).
  REQUIRE(res.centres[0].z() == Approx(r).epsilon(1e-14));
  REQUIRE(std::hypot(res.centres[0].x(), res.centres[0].y()) <= R - r);
  // Sphere 0 may lie too far from the wall for a floor + wall + sphere vertex: then sphere 1
  // goes to a random free floor spot. Otherwise it touches all three.
  const vec3<double>& c1 = res.centres[1];
  REQUIRE(c1.z() == Approx(r).epsilon(1e-14));
  if (std::hypot(res.centres[0].x(), res.centres[0].y()) + 2 * r >= R - r) {
    REQUIRE(std::hypot(c1.x(), c1.y()) == Approx(R - r).epsilon(1e-12));
    REQUIRE((c1 - res.centres[0]).norm() == Approx(2 * r).epsilon(1e-12));
  }
  REQUIRE(res.bed_height == Approx(2 * r));
  REQUIRE(res.packing_fraction == Approx(2 * (4.0 / 3.0) * r * r * r / (R * R * 2 * r)).epsilon(1e-12));
}

TEST_CASE("deposit: each sphere goes to the lowest 3-support position (brute force)", "[generation][deposit]") {
  // Against an independent O(N³) enumeration of every floor/wall/sphere triplet (dense angle
  // sampling for sphere–sphere–wall): with equal radii the chosen centre is the lowest valid
  // vertex exactly; with unequal radii the radius classes may pick a slightly higher one.
  const double R = 0.5e-3;
  SECTION("equal radii: exact") {
    const std::vector<double> radii(40, 0.09e-3);
    for (std::uint64_t seed : {1u, 5u}) {
      deposit_parameters p;
      p.cylinder_radius = R;
      p.seed = seed;
      const deposit_result res = deposit_in_cylinder(radii, p);
      REQUIRE(res.dropped.empty());
      std::size_t checked = 0;
      for (std::size_t i = 1; i < radii.size(); ++i) {
        const double lowest = brute_force_lowest(radii, res, R, i);
        if (std::isinf(lowest)) {
          REQUIRE(res.centres[i].z() == Approx(radii[i]).epsilon(1e-12));  // random floor spot
          continue;
        }
        ++checked;
        REQUIRE(res.centres[i].z() == Approx(lowest).margin(1e-9 * radii[i]));
      }
      REQUIRE(checked > 32);
    }
  }
  SECTION("unequal radii: lowest up to the radius classes") {
    const auto radii = radii_from_diameters(sample_diameters(uniform_by_number{0.12e-3, 0.24e-3}, 50, 3));
    deposit_parameters p;
    p.cylinder_radius = R;
    const deposit_result res = deposit_in_cylinder(radii, p);
    REQUIRE(res.dropped.empty());
    std::size_t exact = 0, checked = 0;
    double worst_excess = 0.0;
    for (std::size_t i = 1; i < radii.size(); ++i) {
      const double lowest = brute_force_lowest(radii, res, R, i);
      if (std::isinf(lowest)) continue;
      ++checked;
      const double excess = res.centres[i].z() - lowest;
      REQUIRE(excess >= -1e-9 * radii[i]);  // nothing valid is lower than the true lowest
      if (excess <= 1e-9 * radii[i]) ++exact;
      worst_excess = std::max(worst_excess, excess / radii[i]);
    }
    // Measured: 46 of 48 exact, worst excess 0.007 r.
    REQUIRE(double(exact) >= 0.85 * double(checked));
    REQUIRE(worst_excess < 0.25);
  }
  SECTION("unequal radii, enable_exact_search: exact") {
    const auto radii = radii_from_diameters(sample_diameters(uniform_by_number{0.12e-3, 0.24e-3}, 50, 3));
    deposit_parameters p;
    p.cylinder_radius = R;
    p.enable_exact_search = true;
    const deposit_result res = deposit_in_cylinder(radii, p);
    REQUIRE(res.dropped.empty());
    std::size_t checked = 0;
    for (std::size_t i = 1; i < radii.size(); ++i) {
      const double lowest = brute_force_lowest(radii, res, R, i);
      if (std::isinf(lowest)) continue;
      ++checked;
      REQUIRE(res.centres[i].z() == Approx(lowest).margin(1e-9 * radii[i]));
    }
    REQUIRE(checked > 42);
  }
}

TEST_CASE("deposit: no overlaps and three supports per sphere, polydisperse, canon and wide", "[generation][deposit]") {
  // Brute-force check of every pair: no overlap beyond 1e-9 relative, nothing through floor or
  // wall; every sphere touches ≥ 3 earlier supports, except the few dropped at a random floor
  // spot while no 3-support vertex existed (the first, and early ones in a wide cylinder), which
  // still touch the floor.
  const auto radii = radii_from_diameters(sample_diameters(uniform_by_number{0.12e-3, 0.24e-3}, 2000, 21));
  for (double R : {0.38e-3, 1.0e-3}) {
    deposit_parameters p;
    p.cylinder_radius = R;
    const deposit_result res = deposit_in_cylinder(radii, p);
    INFO("R = " << R);
    REQUIRE(res.dropped.empty());
    REQUIRE(res.centres.size() == radii.size());
    REQUIRE(worst_overlap(radii, res, R) < 1e-9);
    std::size_t floor_only = 0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
      if (support_count(radii, res, R, i) >= 3) continue;
      ++floor_only;
      REQUIRE(res.centres[i].z() == Approx(radii[i]).epsilon(1e-12));
    }
    // Measured: 1 in the canon, 2 for R = 1 mm.
    REQUIRE(floor_only >= 1);
    REQUIRE(floor_only <= (R < 1e-3 ? 2u : 20u));
    double top = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) top = std::max(top, res.centres[i].z() + radii[i]);
    REQUIRE(res.bed_height == top);
  }
}

TEST_CASE("deposit: packing fraction of a monodisperse deposit in a wide cylinder", "[generation][deposit]") {
  // Sequential lowest-vertex deposits are loose random packings: LMGC90-type deposits give
  // φ ≈ 0.55–0.58 in the bulk (MODEL.md §2.1). Measured here, 3000 beads of d = 0.18 mm in
  // R = 2 mm: φ = 0.547 over the whole bed (wall layer and rough top included) and 0.612 in the
  // core 2 d away from floor, wall and top (denser than drop-and-roll: the global lowest-vertex
  // rule fills every pocket of a layer before the next). 1e5 beads: 0.588 and 0.608.
  const double r = 0.09e-3, R = 2e-3;
  const std::vector<double> radii(3000, r);
  deposit_parameters p;
  p.cylinder_radius = R;
  const deposit_result res = deposit_in_cylinder(radii, p);
  REQUIRE(res.dropped.empty());
  const double core = core_packing_fraction(radii, res, R, 4 * r);
  REQUIRE(res.packing_fraction > 0.5);
  REQUIRE(res.packing_fraction < 0.6);
  REQUIRE(core > 0.5);
  REQUIRE(core < 0.64);
  // And the bookkeeping: φ = N (4/3)π r³ / (π R² H).
  REQUIRE(res.packing_fraction ==
          Approx(3000 * 4.0 / 3.0 * r * r * r / (R * R * res.bed_height)).epsilon(1e-12));
}

TEST_CASE("deposit: reproducible from the seed", "[generation][deposit]") {
  // Same radii and seed give the same centres bit for bit; another seed moves the first sphere
  // and hence the whole deposit.
  const auto radii = radii_from_diameters(sample_diameters(uniform_by_number{0.12e-3, 0.24e-3}, 500, 4));
  deposit_parameters p;
  p.cylinder_radius = 0.38e-3;
  const deposit_result a = deposit_in_cylinder(radii, p);
  const deposit_result b = deposit_in_cylinder(radii, p);
  p.seed = 2;
  const deposit_result c = deposit_in_cylinder(radii, p);
  REQUIRE(a.centres == b.centres);
  REQUIRE(a.bed_height == b.bed_height);
  REQUIRE(a.centres != c.centres);
}

TEST_CASE("deposit: spheres that fit nowhere are reported, never lost", "[generation][deposit]") {
  // A lid at 1 mm fills up: the spheres beyond capacity are listed in `dropped` with NaN
  // centres, every placed one stays below the lid; a sphere wider than the tube is dropped at once.
  const double R = 0.38e-3;
  auto radii = radii_from_diameters(sample_diameters(uniform_by_number{0.12e-3, 0.24e-3}, 300, 8));
  radii[5] = 0.5e-3;  // larger than R
  deposit_parameters p;
  p.cylinder_radius = R;
  p.max_height = 1e-3;
  const deposit_result res = deposit_in_cylinder(radii, p);
  REQUIRE(std::find(res.dropped.begin(), res.dropped.end(), std::size_t(5)) != res.dropped.end());
  REQUIRE(res.dropped.size() > 200);  // ~25 beads fit below 1 mm in this tube
  REQUIRE(std::is_sorted(res.dropped.begin(), res.dropped.end()));
  std::size_t placed = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const bool is_dropped = std::binary_search(res.dropped.begin(), res.dropped.end(), i);
    REQUIRE(is_placed(res.centres[i]) == !is_dropped);
    if (!is_dropped) {
      ++placed;
      REQUIRE(res.centres[i].z() + radii[i] <= p.max_height * (1 + 1e-9));
    }
  }
  REQUIRE(placed + res.dropped.size() == radii.size());
  REQUIRE(res.bed_height <= p.max_height * (1 + 1e-9));
  REQUIRE(worst_overlap(radii, res, R) < 1e-9);
}

TEST_CASE("deposit: bad input throws moreau::error naming the value", "[generation][deposit]") {
  // Radii must be finite and > 0, the cylinder radius > 0, the lid > 0, the tolerance in (0, 1e-3].
  deposit_parameters p;
  p.cylinder_radius = 1e-3;
  const std::vector<double> good{1e-4, 1e-4};
  REQUIRE_NOTHROW(deposit_in_cylinder(good, p));
  REQUIRE(deposit_in_cylinder(std::vector<double>{}, p).centres.empty());
  REQUIRE_THROWS_WITH(deposit_in_cylinder(std::vector<double>{1e-4, -1e-4}, p), Catch::Contains("radii[1]"));
  REQUIRE_THROWS_AS(deposit_in_cylinder(std::vector<double>{std::nan("")}, p), moreau::error);
  deposit_parameters q = p;
  q.cylinder_radius = 0.0;
  REQUIRE_THROWS_WITH(deposit_in_cylinder(good, q), Catch::Contains("cylinder_radius"));
  q = p;
  q.max_height = -1.0;
  REQUIRE_THROWS_WITH(deposit_in_cylinder(good, q), Catch::Contains("max_height"));
  q = p;
  q.overlap_tolerance = 0.1;
  REQUIRE_THROWS_WITH(deposit_in_cylinder(good, q), Catch::Contains("overlap_tolerance"));
}
