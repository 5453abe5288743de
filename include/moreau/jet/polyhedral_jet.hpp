// SPDX-License-Identifier: MIT
// The abrasive water jet with angular garnet: the run of abrasive_jet.hpp (Laniel et al. 2017,
// MODEL.md §0.1 steps 1–7) with every abrasive bead a random garnet-like convex polyhedron of
// the bead's volume-equivalent diameter (shapes::random_grain), the water beads staying
// spheres: the paper's stated next step. The world is world<polyhedral_jet_config>, a mixed
// shape set (scene/polyhedral_world.hpp).
//
// What differs from run_jet, and why:
// - The abrasive beads are drawn before the deposit (assign_phases on the volume of a deposit
//   of the spheres, see run_polyhedral_jet). A grain reaches beyond the sphere of its volume, so putting it in
//   place of a settled sphere would overlap its neighbours, and Moreau–Jean never pushes an
//   overlap out (MODEL.md §4.3). Each grain is deposited as its bounding sphere instead, then
//   the mixed sample settles with the true shapes.
// - After settling, the water-bead density follows eq. M with the measured volume V = S H_s and
//   the abrasive set kept, so Cv = V_ab/V is the achieved ratio (reported), as in run_jet.
// - λ_k of a grain uses its volume-equivalent radius (MODEL.md eq. λ for a sphere of its mass).
// Everything else (walls, launch, drag, sinks, sensor, Δt from the smallest radius) is shared
// with run_jet, so the two result lines compare one to one.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/drag/quadratic.hpp>
#include <moreau/jet/abrasive_jet.hpp>
#include <moreau/scene/world.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include <moreau/shapes/sphere.hpp>

namespace moreau::jet {

/// Water beads as spheres, garnet as convex polyhedra, with quadratic air drag.
struct polyhedral_jet_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
  using drag = moreau::drag::quadratic;
};

/// The garnet grains: hulls of random points on an ellipsoid (shapes::random_grain).
struct grain_shape {
  int vertex_count = 20;        ///< points drawn per grain, ≥ 4; more = rounder [-]
  double aspect_middle = 0.8;   ///< middle / long semi-axis, in (0, 1] [-]
  double aspect_short = 0.6;    ///< short / long semi-axis, in (0, 1] [-]
};

namespace detail {
inline double kept_bead_volume(const std::vector<double>& radii) {
  double v = 0;
  for (const double r : radii) v += 4.0 / 3.0 * math::pi<double> * r * r * r;
  return v;
}
}  // namespace detail

/// Steps 1–7 with polyhedral abrasive; the same jet_run as run_jet (analyze() applies as is).
template <class Progress = no_progress, class Observer = null_observer>
[[nodiscard]] jet_run run_polyhedral_jet(const jet_parameters& p, const grain_shape& grains = {},
                                         Progress&& progress = {}, Observer&& observer = {}) {
  constexpr const char* where = "moreau::jet::run_polyhedral_jet";
  jet_run run = detail::start_run(p);
  const double R = p.canon_diameter / 2;
  split_mix64 seeds(p.seed);
  const std::uint64_t seed_granulometry = seeds(), seed_deposit = seeds(), seed_solver = seeds(), seed_phases = seeds(),
                      seed_grains = seeds();

  // 1. Granulometry, then the abrasive beads (see the file header).
  const auto t_deposit = std::chrono::steady_clock::now();
  const std::vector<double> radii = detail::draw_radii(p, run.canon_area, seed_granulometry);
  run.sample.beads_requested = radii.size();

  // 2. The grains, the abrasive set and the deposit. The sample volume the set is drawn on is
  //    that of a deposit of the spheres (~0.03 s): with grains the sample settles ~6 % taller
  //    (4.80 against 4.55 mm at Cv = 5 %, seed 1), so Cv comes out 4.75 % for 5 %; the achieved
  //    value is what the run reports and uses (eq. M). A deposit of the drawn grains' bounding
  //    spheres overshoots instead (5.9 % for 5 %): it is looser than the settled grains.
  std::vector<shapes::convex_polyhedron<double>> grain_of(radii.size(), shapes::cube(1.0));
  std::vector<quat<double>> orientation(radii.size(), quat<double>::Identity());
  split_mix64 rng(seed_grains);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    grain_of[i] = shapes::random_grain<double>({.vertex_count = grains.vertex_count,
                                                .aspect_middle = grains.aspect_middle,
                                                .aspect_short = grains.aspect_short,
                                                .equivalent_diameter = 2 * radii[i]},
                                               rng());
    orientation[i] = quat<double>(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5)
                         .normalized();
  }
  const deposit_result sphere_deposit = deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = seed_deposit});
  require(sphere_deposit.bed_height > 0, where, "the deposit placed no bead; beads requested", radii.size());
  const phase_assignment drawn = assign_phases(radii, run.canon_area * sphere_deposit.bed_height,
                                               {.abrasive_volume_ratio = p.abrasive_volume_ratio,
                                                .abrasive_density = p.abrasive_density,
                                                .water_density = p.water_density,
                                                .seed = seed_phases});
  std::vector<double> deposit_radii = radii;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!drawn.is_abrasive[i]) continue;
    deposit_radii[i] = grain_of[i].bounding_radius();
    require(deposit_radii[i] < R, where, "a grain's bounding radius must be below the canon radius; grain radius",
            deposit_radii[i]);
  }
  const deposit_result deposit = deposit_in_cylinder(deposit_radii, {.cylinder_radius = R, .seed = seed_deposit});
  run.sample.dropped = deposit.dropped.size();
  run.sample.deposit_packing_fraction = deposit.packing_fraction;
  run.deposit_seconds = detail::seconds_since(t_deposit);

  // 3. The mixed world, the walls of run_jet, gravity settling of the true shapes.
  using world_type = world<polyhedral_jet_config>;
  world_type w{detail::jet_world_definition<world_type>(p, seed_solver)};
  const detail::jet_materials materials = detail::add_jet_materials(w, p);
  const detail::jet_walls walls = detail::add_jet_walls(w, p, deposit.bed_height, materials);
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  std::vector<double> kept_radii;
  std::vector<bool> kept_abrasive;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (std::isnan(deposit.centres[i].x())) continue;
    const rigid_body_state<double> state{.position = deposit.centres[i], .orientation = orientation[i],
                                         .material = materials.settling};
    if (drawn.is_abrasive[i])
      w.add_body(grain_of[i], state);
    else
      w.add_body(shapes::sphere<double>{radii[i]}, state);
    kept_radii.push_back(radii[i]);
    kept_abrasive.push_back(drawn.is_abrasive[i]);
    r_min = std::min(r_min, radii[i]);
    r_max = std::max(r_max, radii[i]);
  }
  run.sample.beads = w.body_count();
  require(run.sample.beads > 0, where, "the deposit placed no bead; beads requested", run.sample.beads_requested);
  detail::settle(w, run, deposit.bed_height, [&] {
    double h = 0;
    for (std::size_t i = 0; i < w.body_count(); ++i) {
      double top = w.bodies().bounding_radius[i];
      if (w.is_polyhedron(i)) {
        const quat<double>& q = w.bodies().orientation[i];
        top = (q * w.polyhedron(i).support(q.conjugate() * vec3<double>::UnitZ())).z();
      }
      h = std::max(h, w.bodies().position[i].z() + top);
    }
    return h;
  });
  const double kept_volume = detail::kept_bead_volume(kept_radii);
  run.sample.packing_fraction = kept_volume / run.sample.volume;

  // 4. Eq. M with the measured volume and the abrasive set drawn in step 1.
  phase_assignment& ph = run.sample.phases;
  ph = drawn;
  ph.is_abrasive = kept_abrasive;
  ph.abrasive_count = 0;
  ph.abrasive_volume = 0;
  for (std::size_t i = 0; i < kept_radii.size(); ++i)
    if (kept_abrasive[i]) {
      ++ph.abrasive_count;
      ph.abrasive_volume += 4.0 / 3.0 * math::pi<double> * kept_radii[i] * kept_radii[i] * kept_radii[i];
    }
  ph.water_bead_volume = kept_volume - ph.abrasive_volume;
  require(ph.water_bead_volume > 0, where, "no water beads left: abrasive_volume_ratio too high",
          p.abrasive_volume_ratio);
  require(ph.abrasive_volume < run.sample.volume, where, "abrasive volume exceeds the sample volume; Cv",
          p.abrasive_volume_ratio);
  ph.achieved_volume_ratio = ph.abrasive_volume / run.sample.volume;
  ph.water_bead_density = p.water_density * (run.sample.volume - ph.abrasive_volume) / ph.water_bead_volume;
  ph.mixture_density =
      ph.achieved_volume_ratio * p.abrasive_density + (1 - ph.achieved_volume_ratio) * p.water_density;
  detail::apply_phases(w, run, materials, kept_radii);

  detail::launch_and_fly(w, run, walls, seed_solver, r_min, r_max, progress, observer);
  return run;
}

}  // namespace moreau::jet
