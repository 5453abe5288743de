// SPDX-License-Identifier: MIT
// A dense packing for kernel benchmarks: an FCC lattice of spheres (radii 0.995–1 r, seeded)
// in a box of five walls under gravity, stepped until its contact network is established.
#pragma once

#include <cmath>
#include <cstdio>

#include <moreau/moreau.hpp>

namespace moreau::bench {

/// Fills `w` with about `target` spheres of radius `r` [m]; returns the number placed.
template <class World> std::size_t fill_fcc_box(World& w, std::size_t target, double r, std::uint64_t seed = 1) {
  const auto m = w.add_material({.density = 2500});
  const double a = 2.0 * std::sqrt(2.0) * r;  // FCC lattice constant: nearest neighbours at 2r
  const auto cells_side = static_cast<int>(std::ceil(std::cbrt(double(target) / 4.0 / 2.0)));  // box 1:1:2
  const double lx = cells_side * a + r, ly = lx;
  w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, m);
  w.add(boundaries::plane<double>{.point = {-r, 0, 0}, .normal = {1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {lx - r, 0, 0}, .normal = {-1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, -r, 0}, .normal = {0, 1, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, ly - r, 0}, .normal = {0, -1, 0}}, m);
  const vec3<double> basis[4] = {{0, 0, 0}, {a / 2, a / 2, 0}, {a / 2, 0, a / 2}, {0, a / 2, a / 2}};
  split_mix64 rng(seed);
  std::size_t placed = 0;
  for (int k = 0; placed < target; ++k)
    for (int j = 0; j < cells_side && placed < target; ++j)
      for (int i = 0; i < cells_side && placed < target; ++i)
        for (const auto& b : basis) {
          if (placed == target) break;
          const vec3<double> x = vec3<double>(i * a, j * a, k * a + r) + b;
          if (x.x() > lx - 2 * r || x.y() > ly - 2 * r) continue;
          w.add_body({r * (0.995 + 0.005 * rng.uniform())}, {.position = x, .material = m});
          ++placed;
        }
  return placed;
}

}  // namespace moreau::bench
