// SPDX-License-Identifier: MIT
// The stages of an AWJ run (Laniel et al. 2017, MODEL.md §0.1 steps 1–7), each a function over
// any world the library builds, so a user's main() can compose the jet with another drag, law,
// integrator or shape set (abrasive_jet.hpp's run_jet<Config> is one such composition):
//   draw_sample      granulometry, [polyhedra: grains and the abrasive set], geometric deposit
//   jet_definition   the world's runtime numbers (gravity, μ, θ, solver, drag below z = 0)
//   add_jet_materials, add_jet_walls   settling material, garnet, steel, target; canon, floor, target
//   add_sample       the deposited beads as bodies (spheres, or grains where the set holds them)
//   settle           gravity settling on the temporary floor; H_s and V = S H_s
//   assign_sample_phases, apply_phases   abrasive set and eq. M's water-bead density on the bodies
//   launch_and_fly   floor removed, the launch (launch.hpp: every bead at v0, or by the stream
//                    through the tube), the flight onto the sensed target
//
// Geometry (MODEL.md §7): jet axis along −z, canon = inner wall of the tube x² + y² ≤ R_c²,
// 0 ≤ z ≤ L_c (from z = d_max in flight, see add_jet_walls); exit plane z = 0 (also the
// temporary floor); target plane z = −h, normal +z. Beads that leave the region of interest
// (radially beyond the sink radius, or resting on the target longer than the stop time) are
// removed so the cost stays bounded.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/core/type_list.hpp>
#include <moreau/drag/quadratic.hpp>
#include <moreau/io/checkpoint.hpp>
#include <moreau/jet/impact_recorder.hpp>
#include <moreau/jet/jet_run.hpp>
#include <moreau/jet/launch.hpp>
#include <moreau/jet/phases.hpp>
#include <moreau/jet/target_sensor.hpp>
#include <moreau/particles/generation/deposit.hpp>
#include <moreau/particles/generation/size_distributions.hpp>
#include <moreau/scene/world.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include <moreau/shapes/sphere.hpp>

namespace moreau::jet {

/// Does the Config's shape set hold convex polyhedra (the garnet grains)?
template <class Config>
inline constexpr bool has_grains =
    contains_v<moreau::shapes::convex_polyhedron<typename Config::scalar>, typename Config::shapes>;

/// The independent random streams of one run, all drawn from jet_parameters::seed.
struct jet_seeds {
  std::uint64_t granulometry, deposit, solver, phases, grains;
  explicit jet_seeds(std::uint64_t seed) {
    split_mix64 s(seed);
    granulometry = s();
    deposit = s();
    solver = s();
    phases = s();
    grains = s();
  }
};

/// A run with validated parameters, its canon section S = π R_c² and its exit velocity v0.
[[nodiscard]] inline jet_run start_run(const jet_parameters& p) {
  p.validate();
  jet_run run;
  run.parameters = p;
  const double R = p.canon_diameter / 2;
  run.canon_area = math::pi<double> * R * R;
  run.exit_velocity = p.launch_velocity();
  return run;
}

/// The drawn and deposited sample, before any world exists (steps 1–2).
struct sample_draw {
  std::vector<double> radii;                        ///< volume-equivalent radius per drawn bead [m]
  generation::deposit_result deposit;               ///< centres (NaN: not placed), bed height
  /// With grains: each bead's hull and orientation, and the abrasive set drawn on the volume of a
  /// deposit of the spheres (see draw_sample).
  std::vector<moreau::shapes::convex_polyhedron<double>> grains;
  std::vector<quat<double>> orientations;
  phase_assignment drawn{};
};

namespace detail {
// Bead radii drawn from the granulometry until their volume fills φ = 0.6 of the intended
// column (or bead_count of them).
inline std::vector<double> draw_radii(const jet_parameters& p, double canon_area, std::uint64_t seed) {
  const generation::uniform_by_number sizes{p.bead_diameter_min, p.bead_diameter_max};
  sizes.validate();
  std::vector<double> radii;
  split_mix64 rng(seed);
  const double target_volume = 0.6 * canon_area * p.column_height;
  double volume = 0;
  while (p.bead_count > 0 ? radii.size() < p.bead_count : volume < target_volume) {
    const double r = sizes.sample(rng) / 2;
    radii.push_back(r);
    volume += 4.0 / 3.0 * math::pi<double> * r * r * r;
  }
  return radii;
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline phase_parameters phase_rule(const jet_parameters& p, std::uint64_t seed) {
  return {.abrasive_volume_ratio = p.abrasive_volume_ratio, .abrasive_density = p.abrasive_density,
          .water_density = p.water_density, .seed = seed};
}
}  // namespace detail

/// Steps 1–2: granulometry, then the geometric deposit in the canon on the floor z = 0.
/// With grains (has_grains<Config>) the abrasive beads are drawn before the deposit: a grain
/// reaches beyond the sphere of its volume, so putting it in place of a settled sphere would
/// overlap its neighbours, and Moreau–Jean never pushes an overlap out (MODEL.md §4.3). Each
/// grain is deposited as its bounding sphere instead, and the mixed sample settles with the true
/// shapes. The set is drawn on the volume of a deposit of the spheres (~0.03 s): with grains the
/// sample settles ~6 % taller (4.80 against 4.55 mm at Cv = 5 %, seed 1), so Cv comes out 4.75 %
/// for 5 %; the achieved value is what the run reports and uses (eq. M). A deposit of the drawn
/// grains' bounding spheres overshoots instead (5.9 % for 5 %): it is looser than the settled grains.
template <class Config> [[nodiscard]] sample_draw draw_sample(jet_run& run, const jet_seeds& seeds) {
  const jet_parameters& p = run.parameters;
  const double R = p.canon_diameter / 2;
  const auto t_deposit = std::chrono::steady_clock::now();
  sample_draw s;
  s.radii = detail::draw_radii(p, run.canon_area, seeds.granulometry);
  run.sample.beads_requested = s.radii.size();
  std::vector<double> deposit_radii = s.radii;
  if constexpr (has_grains<Config>) {
    constexpr const char* where = "moreau::jet::draw_sample";
    s.grains.assign(s.radii.size(), moreau::shapes::cube(1.0));
    s.orientations.assign(s.radii.size(), quat<double>::Identity());
    split_mix64 rng(seeds.grains);
    for (std::size_t i = 0; i < s.radii.size(); ++i) {
      s.grains[i] = moreau::shapes::random_grain<double>({.vertex_count = p.grains.vertex_count,
                                                          .aspect_middle = p.grains.aspect_middle,
                                                          .aspect_short = p.grains.aspect_short,
                                                          .equivalent_diameter = 2 * s.radii[i]},
                                                         rng());
      s.orientations[i] =
          quat<double>(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5).normalized();
    }
    const generation::deposit_result sphere_deposit =
        generation::deposit_in_cylinder(s.radii, {.cylinder_radius = R, .seed = seeds.deposit});
    require(sphere_deposit.bed_height > 0, where, "the deposit placed no bead; beads requested", s.radii.size());
    s.drawn = assign_phases(s.radii, run.canon_area * sphere_deposit.bed_height, detail::phase_rule(p, seeds.phases));
    for (std::size_t i = 0; i < s.radii.size(); ++i) {
      if (!s.drawn.is_abrasive[i]) continue;
      deposit_radii[i] = s.grains[i].bounding_radius();
      require(deposit_radii[i] < R, where, "a grain's bounding radius must be below the canon radius; grain radius",
              deposit_radii[i]);
    }
  }
  s.deposit = generation::deposit_in_cylinder(deposit_radii, {.cylinder_radius = R, .seed = seeds.deposit});
  run.sample.dropped = s.deposit.dropped.size();
  run.sample.deposit_packing_fraction = s.deposit.packing_fraction;
  run.deposit_seconds = detail::seconds_since(t_deposit);
  return s;
}

/// The runtime numbers of a jet world: gravity, μ, θ, the settling solver, air drag below z = 0.
/// Each is set where the Config's policies have it (a compliant law has no solver tolerance to
/// use, Stokes drag no drag coefficient); a Config with `static void configure(definition&)`
/// then edits the result (e.g. a Hertz–Mindlin Young's modulus).
template <class World>
[[nodiscard]] typename World::definition jet_definition(const jet_parameters& p, std::uint64_t seed_solver) {
  typename World::definition d{};
  d.gravity = {0, 0, -9.81};
  if constexpr (requires { d.contact_law.friction; }) d.contact_law.friction = p.abrasive_friction;
  if constexpr (requires { d.contact_law.restitution; }) d.contact_law.restitution = 0.0;  // every bead pair
  if constexpr (requires { d.integrator.theta; }) d.integrator.theta = p.theta;
  if constexpr (requires { d.solver.tolerance; }) d.solver.tolerance = p.tolerance;
  if constexpr (requires { d.solver.sweeps_per_check; }) d.solver.sweeps_per_check = 10;
  if constexpr (requires { d.solver.max_checks; }) d.solver.max_checks = 500;
  if constexpr (requires { d.solver.seed; }) d.solver.seed = seed_solver;
  if constexpr (requires { d.drag.air_density; }) d.drag.air_density = p.air_density;
  if constexpr (requires { d.drag.drag_coefficient; }) d.drag.drag_coefficient = p.drag_coefficient;
  if constexpr (requires { d.drag.region; }) d.drag.region = {.point = {0, 0, 0}, .normal = {0, 0, -1}};
  using config = typename World::config;
  if constexpr (requires { config::configure(d); }) config::configure(d);
  return d;
}

/// The walls of a jet world, in the order add_jet_walls adds them.
struct jet_walls {
  wall_handle canon_settling, canon_flight, floor, target;
};

/// The materials of a jet world before the phases: beads settle at the water density.
struct jet_materials {
  std::uint32_t settling, abrasive, steel, target;
};

template <class World> jet_materials add_jet_materials(World& w, const jet_parameters& p) {
  jet_materials m;
  m.settling = w.add_material({.density = p.water_density});
  m.abrasive = w.add_material({.density = p.abrasive_density});
  m.steel = w.add_material({.density = 7800});
  m.target = w.add_material({.density = 7800});
  return m;
}

/// The canon (a settling and a flight part), the temporary floor and the target.
/// `tube_length`: how far the sample travels in the tube before the exit (a launch by the stream);
/// the flight canon is that much longer.
template <class World>
jet_walls add_jet_walls(World& w, const jet_parameters& p, double deposit_height, const jet_materials& m,
                        double tube_length = 0) {
  const std::uint32_t steel = m.steel;
  const double R = p.canon_diameter / 2;
  const double canon_length = std::max(5e-3, 1.5 * deposit_height);
  jet_walls walls;
  // The canon while the sample settles on the floor: down to the floor.
  walls.canon_settling = w.add(
      boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = R, .length = canon_length}, steel);
  // The canon in flight ends a clearance c = max(d_max, 5 d̄ − h) above the exit plane.
  // For h ≥ 5 d̄ − d_max (0.66 mm by default) c = d_max: the beads of the layer touching the
  // target are out of the tube and escape sideways, and since beads leave at v0 the 0.24 mm cut
  // off does not matter. At h = 0 the target closes the tube: a slit of one or two bead
  // diameters between tube end and target clogs like a silo orifice (beads arch over it; F fell
  // below 5 N within 10 µs), so the slit is widened to 5 mean diameters, an orifice size at
  // which granular discharge rarely jams (Zuriguel et al., PRE 71, 2005), and the jet spreads.
  const double mean_diameter = 0.5 * (p.bead_diameter_min + p.bead_diameter_max);
  const double clearance = std::max(p.bead_diameter_max, 5 * mean_diameter - p.standoff);
  require(clearance < canon_length, "moreau::jet::run_jet",
          "the canon is shorter than its clearance above the target; bead_diameter_max", p.bead_diameter_max);
  walls.canon_flight = w.add(boundaries::cylinder<double>{.origin = {0, 0, clearance}, .axis = {0, 0, 1},
                                                          .radius = R, .length = canon_length + tube_length - clearance},
                             steel);
  w.set_wall_enabled(walls.canon_flight, false);
  walls.floor = w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, steel);
  walls.target = w.add(boundaries::plane<double>{.point = {0, 0, -p.standoff}, .normal = {0, 0, 1}}, m.target);
  w.set_wall_enabled(walls.target, false);
  return walls;
}

/// The beads a world holds after add_sample, one entry per body slot.
struct sample_beads {
  std::vector<double> radii;         ///< volume-equivalent radius [m]
  std::vector<bool> abrasive;        ///< drawn abrasive (worlds with grains only)
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
};

/// The deposited beads as bodies of `w` at `material`: spheres, and with grains the drawn
/// abrasive beads as their polyhedra.
template <class World> sample_beads add_sample(World& w, const sample_draw& s, std::uint32_t material) {
  sample_beads out;
  for (std::size_t i = 0; i < s.radii.size(); ++i) {
    if (std::isnan(s.deposit.centres[i].x())) continue;
    if constexpr (has_grains<typename World::config>) {
      const body_state<double> state{.position = s.deposit.centres[i], .orientation = s.orientations[i],
                                           .material = material};
      if (s.drawn.is_abrasive[i])
        w.add_body(s.grains[i], state);
      else
        w.add_body(moreau::shapes::sphere<double>{s.radii[i]}, state);
      out.abrasive.push_back(s.drawn.is_abrasive[i]);
    } else {
      w.add_body({s.radii[i]}, {.position = s.deposit.centres[i], .material = material});
    }
    out.radii.push_back(s.radii[i]);
    out.r_min = std::min(out.r_min, s.radii[i]);
    out.r_max = std::max(out.r_max, s.radii[i]);
  }
  require(w.body_count() > 0, "moreau::jet::run_jet", "the deposit placed no bead; beads requested", s.radii.size());
  return out;
}

/// Top of the sample, max(z + reach upwards) over the bodies [m].
template <class World> [[nodiscard]] double sample_top(const World& w) {
  double h = 0;
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    if constexpr (has_grains<typename World::config>) {
      double top = w.bodies().bounding_radius[i];
      if (w.is_polyhedron(i)) {
        const quat<double>& q = w.bodies().orientation[i];
        top = (q * w.polyhedron(i).support(q.conjugate() * vec3<double>::UnitZ())).z();
      }
      h = std::max(h, w.bodies().position[i].z() + top);
    } else {
      h = std::max(h, w.bodies().position[i].z() + w.bodies().shape[i].radius);
    }
  }
  return h;
}

/// Step 3: gravity settling on the floor until KE < settle_energy_ratio · Σ m g H_deposit; then
/// the sample height H_s = sample_top and volume V = S H_s, and φ = bead volume / V.
template <class World> void settle(World& w, jet_run& run, double deposit_height, const sample_beads& beads) {
  const jet_parameters& p = run.parameters;
  const auto t_settle = std::chrono::steady_clock::now();
  double weight = 0;
  for (const double im : w.bodies().inverse_mass) weight += 9.81 / im;
  const double energy_scale = weight * deposit_height;
  for (run.sample.settle_steps = 0; run.sample.settle_steps < p.settle_max_steps; ++run.sample.settle_steps) {
    w.step(p.settle_time_step);
    if (run.sample.settle_steps > 10 && w.kinetic_energy() < p.settle_energy_ratio * energy_scale) {
      run.sample.settled = true;
      break;
    }
  }
  run.settle_seconds = detail::seconds_since(t_settle);
  run.sample.height = sample_top(w);
  run.sample.volume = run.canon_area * run.sample.height;
  double bead_volume = 0;
  for (const double r : beads.radii) bead_volume += moreau::shapes::sphere<double>{r}.volume();
  run.sample.packing_fraction = bead_volume / run.sample.volume;
}

/// Step 4: abrasive beads at random to Cv, water beads at the corrected density (eq. M), on the
/// measured volume. With grains the abrasive set is the one drawn before the deposit (kept
/// beads only), and Cv = V_ab/V is the achieved ratio.
inline void assign_sample_phases(jet_run& run, const sample_draw& s, const sample_beads& beads, const jet_seeds& seeds) {
  const jet_parameters& p = run.parameters;
  phase_assignment& ph = run.sample.phases;
  if (beads.abrasive.empty()) {
    ph = assign_phases(beads.radii, run.sample.volume, detail::phase_rule(p, seeds.phases));
    return;
  }
  constexpr const char* where = "moreau::jet::assign_sample_phases";
  ph = s.drawn;
  ph.is_abrasive = beads.abrasive;
  ph.abrasive_count = 0;
  ph.abrasive_volume = 0;
  double kept_volume = 0;
  for (const double r : beads.radii) kept_volume += 4.0 / 3.0 * math::pi<double> * r * r * r;
  for (std::size_t i = 0; i < beads.radii.size(); ++i)
    if (beads.abrasive[i]) {
      ++ph.abrasive_count;
      ph.abrasive_volume += 4.0 / 3.0 * math::pi<double> * beads.radii[i] * beads.radii[i] * beads.radii[i];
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
}

namespace detail {
// The pair parameters of a law for a bead pair with friction μ and no restitution (a law
// without friction or restitution takes what it has).
template <class Law> typename Law::pair_parameters bead_pair(double friction) {
  typename Law::pair_parameters pair{};
  if constexpr (requires { pair.friction; }) pair.friction = friction;
  if constexpr (requires { pair.restitution; }) pair.restitution = 0.0;
  return pair;
}
}  // namespace detail

/// Step 4 on the world: water beads get the density of eq. M and the "equivalent fluid"
/// friction with everything; abrasive beads the garnet density; λ̄ from the (volume-equivalent)
/// radii, one per body slot, by MODEL.md eq. λ (quadratic drag) whatever the world's drag.
template <class World>
void apply_phases(World& w, jet_run& run, const jet_materials& m, std::span<const double> radii) {
  using law = typename World::law;
  const jet_parameters& p = run.parameters;
  const auto water = w.add_material({.density = run.sample.phases.water_bead_density});
  for (const auto other : {m.settling, m.abrasive, m.steel, m.target, water})
    w.set_interaction(water, other, detail::bead_pair<law>(p.water_friction));
  if (p.target_friction)
    for (const auto bead : {water, m.abrasive})
      w.set_interaction(bead, m.target, detail::bead_pair<law>(*p.target_friction));
  for (std::size_t i = 0; i < w.body_count(); ++i)
    w.set_body_material(i, run.sample.phases.is_abrasive[i] ? m.abrasive : water);
  const drag::quadratic::parameters air{.air_density = p.air_density, .drag_coefficient = p.drag_coefficient};
  double lambda_sum = 0;
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    const double mass = 1 / w.bodies().inverse_mass[i];
    lambda_sum += 1 / drag::quadratic::inverse_length(radii[i], mass, air);
  }
  run.sample.mean_drag_length = lambda_sum / double(w.body_count());
}

namespace detail {
// Removes beads beyond the sink radius, and beads resting near the target for stop_time.
class jet_sinks {
 public:
  jet_sinks(const jet_parameters& p, double v0, double r_max)
      : sink_radius_(p.sink_radius), stop_speed_(p.stop_speed_fraction * v0), stop_time_(p.stop_time),
        target_zone_(-p.standoff + 3 * r_max) {}

  template <class Writer> void write_state(Writer& out) const {
    std::vector<std::uint64_t> ids;
    std::vector<double> since;
    for (const auto& [id, t] : stopped_since_) ids.push_back(id), since.push_back(t);
    out.array(ids), out.array(since);
  }
  template <class Reader> void read_state(Reader& in) {
    std::vector<std::uint64_t> ids;
    std::vector<double> since;
    in.array("stopped bead ids", ids), in.array("stopped since", since);
    if (ids.size() != since.size()) in.fail("the stopped beads are inconsistent", ids.size());
    stopped_since_.clear();
    for (std::size_t k = 0; k < ids.size(); ++k) stopped_since_.emplace(ids[k], since[k]);
  }

  template <class World> std::size_t apply(World& w) {
    const auto& b = w.bodies();
    const double now = w.time();
    keep_.assign(b.size(), true);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const auto& x = b.position[i];
      if (std::hypot(x.x(), x.y()) > sink_radius_) {
        keep_[i] = false;
        continue;
      }
      if (x.z() < target_zone_ && b.velocity[i].norm() < stop_speed_) {
        const auto [it, fresh] = stopped_since_.try_emplace(b.id[i], now);
        if (!fresh && now - it->second >= stop_time_) keep_[i] = false;
      } else {
        stopped_since_.erase(b.id[i]);
      }
    }
    return w.remove_bodies_if_not([&](std::size_t slot) { return bool(keep_[slot]); });
  }

 private:
  double sink_radius_, stop_speed_, stop_time_, target_zone_;
  std::vector<bool> keep_;
  std::unordered_map<std::uint64_t, double> stopped_since_;
};

// The flight step: v0 Δt = displacement_fraction · r_min, or time_step; with an explicit
// integrator also at most its accepted fraction of the law's a priori critical step (the
// Rayleigh time of the smallest bead for Hertz–Mindlin), so the run never stops on the guard.
template <class World> double flight_time_step(const World& w, const jet_parameters& p, double v0, double r_min) {
  if (p.time_step > 0) return p.time_step;
  double dt = p.displacement_fraction * r_min / v0;
  if constexpr (World::integrator_type::category == integrator_category::explicit_force) {
    const auto& def = w.parameters();
    for (std::size_t i = 0; i < w.body_count(); ++i) {
      const double r = double(w.bodies().shape[i].radius), m = 1.0 / double(w.bodies().inverse_mass[i]);
      const double critical =
          World::law::critical_time_step(def.contact_law, m / 2, r, m / double(w.bodies().shape[i].volume()));
      dt = std::min(dt, def.integrator.critical_fraction * critical);
    }
  }
  return dt;
}
}  // namespace detail

namespace detail {
// The flight's state beside the world's: the steps done, the beads removed, the run totals,
// the sensor's history and the stopped beads (io::write_checkpoint's program data).
template <class World>
void save_flight(const World& w, const jet_run& run, const jet_sinks& sinks, std::uint64_t steps_done,
                 const std::string& file) {
  io::checkpoint_writer out;
  out.value(steps_done);
  out.value(std::uint64_t(run.beads_removed));
  out.value(run.flight);
  run.sensor->write_state(out);
  sinks.write_state(out);
  io::write_checkpoint(w, file, out.bytes());
}
// Reads it back into the world at launch and the run; returns the steps done.
template <class World> std::uint64_t restore_flight(World& w, jet_run& run, jet_sinks& sinks, const std::string& file) {
  const std::string extra = io::read_checkpoint(w, file);
  io::checkpoint_reader in(extra, file);
  std::uint64_t steps_done = 0, removed = 0;
  in.value("flight steps", steps_done);
  in.value("beads removed", removed);
  in.value("flight totals", run.flight);
  run.sensor->read_state(in);
  sinks.read_state(in);
  in.finish();
  run.beads_removed = std::size_t(removed);
  return steps_done;
}
}  // namespace detail

/// Steps 5–7: floor removed, target in place, the sample launched by `launch` (launch.hpp: the
/// paper's every bead at (0, 0, −v0), or by the stream in the tube), then the flight onto the
/// target, sensed ring by ring; sinks keep the cost bounded. r_min, r_max: smallest and largest
/// (volume-equivalent) radius.
/// `progress(fraction)` is called about every 2 % of the flight; `observer(world, report)` after
/// every flight step. `abrasive_material`: the garnet's material index (the exit crossings and
/// the target impacts tell the phases apart by it).
template <class Launch = homogeneous_launch, class World, class Progress, class Observer>
void launch_and_fly(World& w, jet_run& run, const jet_walls& walls, std::uint64_t seed_solver, double r_min,
                    double r_max, Progress&& progress, Observer&& observer, std::uint32_t abrasive_material = 0) {
  const jet_parameters& p = run.parameters;
  Launch launch(abrasive_material);
  const double v0 = run.exit_velocity;
  if constexpr (!Launch::can_checkpoint)
    require(p.checkpoint_every == 0 && p.restart_file.empty(), "moreau::jet::launch_and_fly",
            "this launch keeps data a checkpoint does not hold: run it without checkpoint or restart; "
            "checkpoint_every",
            p.checkpoint_every);
  w.set_wall_enabled(walls.floor, false);
  w.set_wall_enabled(walls.canon_settling, false);
  w.set_wall_enabled(walls.target, true);
  launch.start(w, run, walls);
  auto& solver = w.parameters().solver;
  if constexpr (requires { solver.tolerance; }) solver.tolerance = p.tolerance;
  if constexpr (requires { solver.sweeps_per_check; }) solver.sweeps_per_check = p.sweeps_per_check;
  if constexpr (requires { solver.max_checks; }) solver.max_checks = p.max_checks;
  if constexpr (requires { solver.seed; }) solver.seed = seed_solver;
  run.time_step = detail::flight_time_step(w, p, launch.top_speed(run), r_min);

  const auto t_flight = std::chrono::steady_clock::now();
  run.sensor.emplace(walls.target, vec3<double>{0, 0, -p.standoff}, p.rings, p.canon_diameter);
  std::optional<impact_recorder> impacts;
  if (p.record_impacts) {
    require(p.checkpoint_every == 0 && p.restart_file.empty(), "moreau::jet::launch_and_fly",
            "the target impacts are not in a checkpoint: record them without checkpoint or restart; checkpoint_every",
            p.checkpoint_every);
    impacts.emplace(walls.target, p.standoff, abrasive_material);
    impacts->set_zone(3 * r_max);
  }
  detail::jet_sinks sinks(p, v0, r_max);
  run.flight.energy_start = w.kinetic_energy() + w.potential_energy();
  const auto steps_until = [&] {
    return static_cast<std::uint64_t>(std::llround(launch.end_time(run) / run.time_step));
  };
  std::uint64_t steps = steps_until();
  const std::uint64_t progress_every = std::max<std::uint64_t>(1, steps / 50);
  std::uint64_t first = 0;
  if (!p.restart_file.empty()) first = detail::restore_flight(w, run, sinks, p.restart_file);
  run.resumed_from_step = first;
  for (std::uint64_t k = first; k < steps && w.body_count() > 0; ++k) {
    ++run.steps_in_process;
    if (k % progress_every == 0) progress(std::min(1.0, double(k) / double(steps)));
    step_report r = w.step(run.time_step);
    const auto t_obs = std::chrono::steady_clock::now();
    (*run.sensor)(w, r);
    launch.observe(std::as_const(w));
    if (impacts) (*impacts)(std::as_const(w));
    observer(std::as_const(w), std::as_const(r));
    run.beads_removed += sinks.apply(w);
    r.observer_seconds = detail::seconds_since(t_obs);
    run.flight.add(r);
    if (p.checkpoint_every > 0 && (k + 1) % p.checkpoint_every == 0)
      detail::save_flight(w, run, sinks, k + 1, p.checkpoint_file);
    steps = steps_until();
  }
  progress(1.0);
  launch.finish(run);
  if (impacts) run.impacts = std::move(impacts->impacts());
  run.flight_seconds = detail::seconds_since(t_flight);
  run.flight.energy_end = w.kinetic_energy() + w.potential_energy();
}

}  // namespace moreau::jet
