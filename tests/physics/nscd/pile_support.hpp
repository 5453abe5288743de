// SPDX-License-Identifier: MIT
// A settled polydisperse pile in a smooth cylinder on a rough floor, shared by the tests
// that compare solvers and laws on the same granular state.
#pragma once

#include "support.hpp"

namespace moreau::test {

struct pile_geometry {
  double tube_radius = 0.01;
  double r_min = 0.0006;
  double r_max = 0.0012;
};

/// Adds the floor (returned), a frictionless tube wall and `count` beads on a staggered lattice.
template <class W> wall_handle build_pile(W& w, int count, const pile_geometry& geometry = {}, std::uint64_t seed = 7) {
  const auto grain = w.add_material({.density = 2500});
  const auto tube_wall = w.add_material({.density = 2500});
  w.set_interaction(grain, tube_wall, {.friction = 0.0, .restitution = 0.0});
  const auto floor = w.add(boundaries::plane<double>{}, grain);
  w.add(boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = geometry.tube_radius, .length = 0.2},
        tube_wall);
  split_mix64 rng(seed);
  const double spacing = 2 * geometry.r_max + 2e-5;
  int placed = 0;
  for (int layer = 0; placed < count; ++layer)
    for (int i = -30; i <= 30 && placed < count; ++i)
      for (int j = -30; j <= 30 && placed < count; ++j) {
        const double shift = (layer % 2) * spacing / 2;
        const vec3<double> x{i * spacing + shift, j * spacing + shift, geometry.r_max + 1e-5 + layer * spacing};
        if (std::hypot(x.x(), x.y()) > geometry.tube_radius - geometry.r_max - 1e-5) continue;
        w.add_body({geometry.r_min + (geometry.r_max - geometry.r_min) * rng.uniform()}, {.position = x, .material = grain});
        ++placed;
      }
  return floor;
}

/// Solid fraction of the layer 2 r_max ≤ z ≤ h/2 (h the bed height), counted by sphere caps.
template <class W> double bottom_packing_fraction(const W& w, double tube_radius) {
  double bed = 0;
  const auto& b = w.bodies();
  for (std::size_t i = 0; i < w.body_count(); ++i) bed = std::max(bed, b.position[i].z() + b.shape[i].radius);
  const double z0 = 0.0, z1 = bed / 2;
  double volume = 0;
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    const double r = b.shape[i].radius, z = b.position[i].z();
    // Volume of the sphere between the planes z0 and z1: ∫ π (r² − (s − z)²) ds over the overlap.
    const double lo = std::max(z0, z - r), hi = std::min(z1, z + r);
    if (hi <= lo) continue;
    const auto primitive = [&](double s) { return math::pi<double> * (r * r * (s - z) - std::pow(s - z, 3) / 3); };
    volume += primitive(hi) - primitive(lo);
  }
  return volume / (math::pi<double> * tube_radius * tube_radius * (z1 - z0));
}

}  // namespace moreau::test
