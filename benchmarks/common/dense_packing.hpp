// SPDX-License-Identifier: MIT
// A dense settled packing for kernel benchmarks: N polydisperse spheres (radii uniform in
// [0.8, 1.2] r) placed by the geometric deposit (jet/deposit.hpp: each at its lowest stable
// position) in a cylinder about as wide as the bed is tall, on a floor, under gravity.
#pragma once

#include <cmath>
#include <vector>

#include <moreau/jet/deposit.hpp>
#include <moreau/moreau.hpp>

namespace moreau::bench {

/// Fills `w` with `count` spheres of mean radius r [m]; returns the number placed.
template <class World> std::size_t fill_deposit(World& w, std::size_t count, double r, std::uint64_t seed = 1) {
  const auto m = w.add_material({.density = 2500});
  split_mix64 rng(seed);
  std::vector<double> radii(count);
  double volume = 0;
  for (double& x : radii) {
    x = r * (0.8 + 0.4 * rng.uniform());
    volume += 4.0 / 3.0 * math::pi<double> * x * x * x;
  }
  // Bed height ≈ diameter at φ ≈ 0.6: V = 0.6 π R² (2R).
  const double R = std::cbrt(volume / (0.6 * 2 * math::pi<double>)) + 2 * r;
  const auto deposit = jet::deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = seed});
  w.add(boundaries::plane<double>{}, m);
  w.add(boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 4 * R + 10 * r}, m);
  std::size_t placed = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::isnan(deposit.centres[i].x())) continue;
    w.add_body({radii[i]}, {.position = deposit.centres[i], .material = m});
    ++placed;
  }
  return placed;
}

}  // namespace moreau::bench
