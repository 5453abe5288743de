// SPDX-License-Identifier: MIT
// A dense settled packing for kernel benchmarks: N polydisperse spheres (radii uniform in
// [0.8, 1.2] r) placed by the geometric deposit (particles/generation/deposit.hpp: each at its lowest stable
// position) in a cylinder on a floor, under gravity. The bed is either as tall as wide (its
// depth grows as N^(1/3)) or a layer of fixed depth whose width grows with N: Gauss–Seidel
// needs more sweeps on a deeper bed (the load of each layer travels down about one contact
// per sweep), so only the layer tells whether the cost per body of a step is O(N).
#pragma once

#include <cmath>
#include <vector>

#include <moreau/particles/generation/deposit.hpp>
#include <moreau/moreau.hpp>

namespace moreau::bench {

enum class bed_shape { as_tall_as_wide, layer };

[[nodiscard]] inline const char* bed_name(bed_shape s) noexcept {
  return s == bed_shape::layer ? "layer" : "tall";
}

/// Depth of a `bed_shape::layer` bed, in mean diameters.
inline constexpr double layer_depth_diameters = 8.0;

/// Fills `w` with `count` spheres of mean radius r [m]; returns the number placed.
template <class World>
std::size_t fill_deposit(World& w, std::size_t count, double r, bed_shape shape = bed_shape::as_tall_as_wide,
                         std::uint64_t seed = 1) {
  const auto m = w.add_material({.density = 2500});
  split_mix64 rng(seed);
  std::vector<double> radii(count);
  double volume = 0;
  for (double& x : radii) {
    x = r * (0.8 + 0.4 * rng.uniform());
    volume += 4.0 / 3.0 * math::pi<double> * x * x * x;
  }
  // At φ ≈ 0.6 a bed of height H in a cylinder of radius R holds V = 0.6 π R² H: H = 2R for
  // the tall bed, H = layer_depth_diameters · 2r for the layer.
  const double R = (shape == bed_shape::as_tall_as_wide
                        ? std::cbrt(volume / (0.6 * 2 * math::pi<double>))
                        : std::sqrt(volume / (0.6 * math::pi<double> * layer_depth_diameters * 2 * r))) +
                   2 * r;
  const auto deposit = generation::deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = seed});
  w.add(boundaries::plane<double>{}, m);
  w.add(boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 4 * R + 10 * r}, m);
  std::size_t placed = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::isnan(deposit.centres[i].x())) continue;
    w.add_body({radii[i]}, {.position = deposit.centres[i], .material = m});
    ++placed;
  }
  // The deposit fills the bed at random spots of the floor; number the bodies in space.
  w.sort_bodies_spatially();
  return placed;
}

/// Brings a deposit to rest quasi-statically: `steps` steps of Δt, each followed by zeroing
/// every velocity (a kinetic quench, the usual way DEM codes relax a packing). The geometric
/// deposit is stable sphere by sphere, not as a whole: stepped freely, a 1e4-sphere bed still
/// creeps after 300 steps (KE ≈ 1e-5 Σ m g r, 100–300 sweeps a step); quenched, it needs a
/// few sweeps a step within 100 steps.
/// `each_step(report)` sees every step's report.
template <class World, class EachStep>
void settle_quenched(World& w, int steps, double dt, EachStep&& each_step) {
  for (int k = 0; k < steps; ++k) {
    each_step(w.step(dt));
    for (auto& v : w.bodies().velocity) v.setZero();
    if constexpr (World::has_rotation)
      for (auto& v : w.bodies().angular_velocity) v.setZero();
    w.bodies_changed();
  }
}

}  // namespace moreau::bench
