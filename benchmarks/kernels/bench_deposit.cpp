// SPDX-License-Identifier: MIT
// Time of the geometric deposit (particles/generation/deposit.hpp) on the beds of the kernel
// benchmarks (common/dense_packing.hpp: radii uniform in [0.8, 1.2] mm, layer 8 mean diameters
// deep or tall as wide), with the packing statistics a faster deposit must keep: the packing
// fraction of the bed's core (away from floor, wall and free surface, where the bed is
// homogeneous) and the mean coordination (contacts per sphere within a gap of 1e-9 relative,
// walls included). One line per bed:
//   bench=deposit bed=layer bodies=N placed=… dropped=… wall_s=… us_per_sphere=… phi_core=… coordination=… bed_height_mm=…
// Usage: bench_deposit [--bodies N ...] [--bed layer|tall] [--seed S]
//   default: layer beds of 1e3, 1e4 and 1e5 bodies.
#include <moreau/particles/generation/deposit.hpp>
#include <moreau/core/random.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using moreau::vec3;

struct bed {
  std::vector<double> radii;
  double R = 0;
};

// The radii and cylinder of common/dense_packing.hpp's fill_deposit (mean radius 1 mm).
bed make_bed(std::size_t count, bool layer, std::uint64_t seed) {
  constexpr double r = 1e-3, pi = 3.14159265358979323846;
  bed b;
  moreau::split_mix64 rng(seed);
  b.radii.resize(count);
  double volume = 0;
  for (double& x : b.radii) {
    x = r * (0.8 + 0.4 * rng.uniform());
    volume += 4.0 / 3.0 * pi * x * x * x;
  }
  b.R = (layer ? std::sqrt(volume / (0.6 * pi * 8.0 * 2 * r)) : std::cbrt(volume / (0.6 * 2 * pi))) + 2 * r;
  return b;
}

struct statistics {
  double phi_core = 0;
  double coordination = 0;
};

// Core: 2.5 mean diameters from the floor, the wall and the free surface (the top 2.5 d below
// the bed height): the volume of the spheres' parts inside it, by 1-D slicing of each sphere in
// z and counting in the disk by centre (a sphere cut by the lateral boundary counts by centre:
// the error is O(d/R) on a band that is a few per cent of the disk).
statistics measure(const bed& b, const moreau::generation::deposit_result& res) {
  constexpr double pi = 3.14159265358979323846, d = 2e-3;
  statistics s;
  const double z0 = 2.5 * d, z1 = res.bed_height - 2.5 * d, Rc = b.R - 2.5 * d;
  double inside = 0;
  // Cell grid for the contact count.
  const double cell = 2.4e-3;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  auto key = [&](const vec3<double>& c) {
    const auto ix = static_cast<std::uint64_t>(std::floor(c.x() / cell) + (1 << 20));
    const auto iy = static_cast<std::uint64_t>(std::floor(c.y() / cell) + (1 << 20));
    const auto iz = static_cast<std::uint64_t>(std::floor(c.z() / cell) + (1 << 20));
    return ix | (iy << 21) | (iz << 42);
  };
  std::size_t placed = 0, contacts = 0;
  for (std::size_t i = 0; i < b.radii.size(); ++i) {
    const vec3<double>& c = res.centres[i];
    if (std::isnan(c.x())) continue;
    ++placed;
    grid[key(c)].push_back(i);
    const double r = b.radii[i];
    if (std::hypot(c.x(), c.y()) < Rc) {
      // Volume of the sphere between z0 and z1: ∫ π (r² − (z − c_z)²) dz over the overlap.
      const double a = std::max(z0, c.z() - r) - c.z(), e = std::min(z1, c.z() + r) - c.z();
      if (e > a) inside += pi * (r * r * (e - a) - (e * e * e - a * a * a) / 3.0);
    }
    if (std::abs(c.z() - r) <= 1e-9 * r) ++contacts;                       // floor
    if (std::abs(std::hypot(c.x(), c.y()) - (b.R - r)) <= 1e-9 * r) ++contacts;  // wall
  }
  if (z1 > z0) s.phi_core = inside / (pi * Rc * Rc * (z1 - z0));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < b.radii.size(); ++i) {
    const vec3<double>& c = res.centres[i];
    if (std::isnan(c.x())) continue;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find(key(c + vec3<double>{dx * cell, dy * cell, dz * cell}));
          if (it == grid.end()) continue;
          for (std::size_t k : it->second) {
            if (k <= i) continue;
            const double gap = (c - res.centres[k]).norm() - b.radii[i] - b.radii[k];
            if (std::abs(gap) <= 1e-9 * (b.radii[i] + b.radii[k])) ++pairs;
          }
        }
  }
  contacts += 2 * pairs;
  s.coordination = placed ? static_cast<double>(contacts) / static_cast<double>(placed) : 0.0;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> counts;
  bool layer = true;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--bodies" && i + 1 < argc) {
      counts.push_back(static_cast<std::size_t>(std::atof(argv[++i])));
    } else if (a == "--bed" && i + 1 < argc) {
      const std::string v = argv[++i];
      if (v != "layer" && v != "tall") {
        std::fprintf(stderr, "bench_deposit: --bed must be layer or tall, got '%s'\n", v.c_str());
        return 2;
      }
      layer = v == "layer";
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: bench_deposit [--bodies N ...] [--bed layer|tall] [--seed S]\n");
      return 2;
    }
  }
  if (counts.empty()) counts = {1000, 10000, 100000};
  for (std::size_t n : counts) {
    const bed b = make_bed(n, layer, seed);
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = moreau::generation::deposit_in_cylinder(b.radii, {.cylinder_radius = b.R, .seed = seed});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const statistics s = measure(b, res);
    std::printf(
        "bench=deposit bed=%s bodies=%zu placed=%zu dropped=%zu wall_s=%.3f us_per_sphere=%.2f phi_core=%.4f "
        "coordination=%.3f bed_height_mm=%.3f\n",
        layer ? "layer" : "tall", n, n - res.dropped.size(), res.dropped.size(), wall, 1e6 * wall / double(n),
        s.phi_core, s.coordination, 1e3 * res.bed_height);
    std::fflush(stdout);
  }
}
