// SPDX-License-Identifier: MIT
// The abrasive water-jet model of Laniel et al. (2017), MODEL.md §0.1 steps 1–7, composed
// from the library: granulometry → geometric deposit in the canon → NSCD gravity settling on
// a temporary floor → measured sample volume → phase assignment (Cv, eq. M) → launch at
// v0 = C_vel sqrt(2p/ρ_w) with the floor removed → flight with quadratic air drag past the
// exit plane → impact on the target plane at stand-off h, sensed ring by ring.
//
// Geometry (MODEL.md §7): jet axis along −z, canon = inner wall of the tube x² + y² ≤ R_c²,
// 0 ≤ z ≤ L_c (from z = d_max in flight, see below); exit plane z = 0 (also the temporary
// floor); target plane z = −h, normal +z.
// Beads that leave the region of interest (radially beyond the sink radius, or resting on the
// target longer than the stop time) are removed so the cost stays bounded.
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
#include <moreau/drag/quadratic.hpp>
#include <moreau/jet/deposit.hpp>
#include <moreau/jet/granulometry.hpp>
#include <moreau/jet/phases.hpp>
#include <moreau/jet/target_sensor.hpp>
#include <moreau/post/gaussian_fit.hpp>
#include <moreau/post/pooled_fit.hpp>
#include <moreau/post/ring_pressure.hpp>
#include <moreau/report/run_report.hpp>
#include <moreau/scene/defaults.hpp>
#include <moreau/scene/integrate.hpp>
#include <moreau/scene/observers.hpp>
#include <moreau/scene/world.hpp>

namespace moreau::jet {

/// The policy bundle of the jet: defaults (spheres, rotation, Signorini–Coulomb, Moreau–Jean,
/// NLGS) plus quadratic air drag.
struct jet_config : defaults<double> {
  using drag = moreau::drag::quadratic;
};

/// Every number of one AWJ run, SI units, defaults of the reference scene (MODEL.md §7).
struct jet_parameters {
  // Canon and sample
  double canon_diameter = 0.76e-3;       ///< D = 2R_c, inner diameter of the focusing tube [m]
  double bead_diameter_min = 0.12e-3;    ///< granulometry: uniform by number on [min, max] [m]
  double bead_diameter_max = 0.24e-3;    ///< largest bead < D/3 to avoid clogging [m]
  double column_height = 4e-3;           ///< intended settled column height; sets the bead count with φ = 0.6 [m]
  std::size_t bead_count = 0;            ///< beads to deposit; 0 = from column_height [-]
  // Phases
  double abrasive_volume_ratio = 0.0;    ///< Cv [-]
  double abrasive_density = 4100.0;      ///< ρ_ab, garnet [kg/m³]
  double water_density = 1000.0;         ///< ρ_w [kg/m³]
  // Launch
  double pressure = 53e6;                ///< water static pressure p [Pa]
  double velocity_coefficient = 0.98;    ///< C_vel [-]
  double exit_velocity = 0.0;            ///< v0 [m/s]; 0 = C_vel sqrt(2p/ρ_w)
  // Air
  double air_density = 1.204;            ///< ρ_air [kg/m³]
  double drag_coefficient = 0.44;        ///< C_d [-]
  // Target and contacts
  double standoff = 10e-3;               ///< h, exit plane to target [m]
  double abrasive_friction = 0.4;        ///< μ abrasive–abrasive and abrasive–wall [-]
  double water_friction = 0.05;          ///< μ of any pair with a water bead ("equivalent fluid") [-]
  std::optional<double> target_friction;  ///< μ bead–target; unset: the pair rule above (μ_w for water beads, μ for abrasive) [-]
  bool canon_in_flight = false;          ///< the canon stays a wall during the flight; false: withdrawn at launch (docs/model.md) [-]
  // Numerics
  double theta = 0.5;                    ///< Moreau–Jean θ [-]
  double time_step = 0.0;                ///< Δt [s]; 0 = v0 Δt = displacement_fraction · r_min
  double displacement_fraction = 0.02;   ///< v0 Δt / r_min when time_step = 0 [-]
  double tolerance = 1.666e-4;           ///< NLGS QM/16 tolerance [-]
  int sweeps_per_check = 10;             ///< NLGS sweeps per check (10: see benchmarks/README.md, "check schedule") [-]
  int max_checks = 1000;                 ///< NLGS check cap: at most 10 000 sweeps per step [-]
  // Settling on the temporary floor
  double settle_time_step = 2e-5;        ///< [s]
  int settle_max_steps = 4000;           ///< cap [-]
  double settle_energy_ratio = 1e-6;     ///< stop when KE < ratio · Σ m g H_s [-]
  // Sinks and end of run
  double sink_radius = 3e-3;             ///< beads beyond this distance from the axis are removed [m]
  double stop_speed_fraction = 0.02;     ///< a bead slower than this × v0 near the target is "stopped" [-]
  double stop_time = 1e-6;               ///< stopped beads are removed after this long [s]
  double end_time = 0.0;                 ///< flight time simulated [s]; 0 = (h + 2.5 H_s)/v0
  // Post-processing
  post::ring_grid rings{};               ///< Δr = 0.1 mm out to 2 mm
  std::uint64_t seed = 1;                ///< every random choice of the run flows from it [-]

  [[nodiscard]] double launch_velocity() const {
    return exit_velocity > 0 ? exit_velocity : velocity_coefficient * std::sqrt(2 * pressure / water_density);
  }

  void validate() const {
    constexpr const char* where = "moreau::jet::jet_parameters";
    require_positive(canon_diameter, where, "canon_diameter");
    require_positive(bead_diameter_min, where, "bead_diameter_min");
    require(bead_diameter_max > bead_diameter_min, where, "bead_diameter_max must be > bead_diameter_min",
            bead_diameter_max);
    require(bead_diameter_max < canon_diameter, where, "bead_diameter_max must be < canon_diameter",
            bead_diameter_max);
    require(bead_count > 0 || (std::isfinite(column_height) && column_height > 0), where,
            "column_height must be finite and > 0 when bead_count = 0", column_height);
    require_positive(abrasive_density, where, "abrasive_density");
    require_positive(water_density, where, "water_density");
    require(std::isfinite(exit_velocity) && exit_velocity >= 0, where, "exit_velocity must be finite and >= 0",
            exit_velocity);
    if (exit_velocity == 0) require_positive(pressure, where, "pressure");
    require_in_range(velocity_coefficient, 0.0, 1.0, where, "velocity_coefficient");
    require(std::isfinite(air_density) && air_density >= 0, where, "air_density must be finite and >= 0", air_density);
    require(std::isfinite(drag_coefficient) && drag_coefficient >= 0, where,
            "drag_coefficient must be finite and >= 0", drag_coefficient);
    require(std::isfinite(standoff) && standoff >= 0, where, "standoff must be finite and >= 0", standoff);
    require(std::isfinite(time_step) && time_step >= 0, where, "time_step must be finite and >= 0", time_step);
    require_positive(displacement_fraction, where, "displacement_fraction");
    require_positive(settle_time_step, where, "settle_time_step");
    require(settle_max_steps > 0, where, "settle_max_steps must be > 0", settle_max_steps);
    if (target_friction)
      require(std::isfinite(*target_friction) && *target_friction >= 0, where, "target_friction must be finite and >= 0",
              *target_friction);
    require(sink_radius > canon_diameter / 2, where, "sink_radius must exceed the canon radius", sink_radius);
    require(std::isfinite(end_time) && end_time >= 0, where, "end_time must be finite and >= 0", end_time);
    rings.validate();
  }
};

/// What the sample preparation measured.
struct sample_report {
  std::size_t beads_requested = 0;   ///< drawn from the granulometry [-]
  std::size_t beads = 0;             ///< deposited and kept [-]
  std::size_t dropped = 0;           ///< the deposit could not place them [-]
  double deposit_packing_fraction = 0;  ///< geometric deposit [-]
  double height = 0;                 ///< H_s after settling, max(z + r) [m]
  double volume = 0;                 ///< V = π R_c² H_s [m³]
  double packing_fraction = 0;       ///< bead volume / V after settling [-]
  int settle_steps = 0;              ///< NSCD steps of the settling [-]
  bool settled = false;              ///< KE fell below the threshold within the cap
  phase_assignment phases{};         ///< abrasive beads, ρ_wb, KS check
  double mean_drag_length = 0;       ///< λ̄ = mean of λ_k over the beads (MODEL.md eq. λ) [m]
};

/// A run: the sample, the launch, and the sensor's raw data (post-processing is separate).
struct jet_run {
  jet_parameters parameters{};
  sample_report sample{};
  double exit_velocity = 0;          ///< v0 [m/s]
  double time_step = 0;              ///< Δt of the flight [s]
  double canon_area = 0;             ///< S = π R_c² [m²]
  std::size_t beads_removed = 0;     ///< by the sinks [-]
  run_totals flight{};               ///< cost and accuracy of the flight
  double deposit_seconds = 0, settle_seconds = 0, flight_seconds = 0;  ///< wall time per phase [s]
  std::optional<target_sensor> sensor; ///< rings and F(t)
};

namespace detail {
// Removes beads beyond the sink radius, and beads resting near the target for stop_time.
class jet_sinks {
 public:
  jet_sinks(const jet_parameters& p, double v0, double r_max)
      : sink_radius_(p.sink_radius), stop_speed_(p.stop_speed_fraction * v0), stop_time_(p.stop_time),
        target_zone_(-p.standoff + 3 * r_max) {}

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

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
/// The walls of a jet world, in the order run_jet adds them.
struct jet_walls {
  wall_handle canon_settling, canon_flight, floor, target;
};

/// The materials of a jet world before the phases: beads settle at the water density.
struct jet_materials {
  std::uint32_t settling, abrasive, steel, target;
};

// A run with validated parameters, its canon section S = π R_c² and its exit velocity v0.
inline jet_run start_run(const jet_parameters& p) {
  p.validate();
  jet_run run;
  run.parameters = p;
  const double R = p.canon_diameter / 2;
  run.canon_area = math::pi<double> * R * R;
  run.exit_velocity = p.launch_velocity();
  return run;
}

// Step 1: bead radii drawn from the granulometry until their volume fills φ = 0.6 of the
// intended column (or bead_count of them).
inline std::vector<double> draw_radii(const jet_parameters& p, double canon_area, std::uint64_t seed) {
  const uniform_by_number sizes{p.bead_diameter_min, p.bead_diameter_max};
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

// The runtime numbers of a jet world: gravity, μ, θ, the settling solver, air drag below z = 0.
template <class World>
typename World::definition jet_world_definition(const jet_parameters& p, std::uint64_t seed_solver) {
  return {.gravity = {0, 0, -9.81},
          .contact_law = {.friction = p.abrasive_friction},
          .integrator = {.theta = p.theta},
          .solver = {.tolerance = p.tolerance, .sweeps_per_check = 10, .max_checks = 500, .seed = seed_solver},
          .drag = {.air_density = p.air_density, .drag_coefficient = p.drag_coefficient,
                   .region = {.point = {0, 0, 0}, .normal = {0, 0, -1}}}};
}

template <class World> jet_materials add_jet_materials(World& w, const jet_parameters& p) {
  jet_materials m;
  m.settling = w.add_material({.density = p.water_density});
  m.abrasive = w.add_material({.density = p.abrasive_density});
  m.steel = w.add_material({.density = 7800});
  m.target = w.add_material({.density = 7800});
  return m;
}

// The canon (a settling and a flight part), the temporary floor and the target.
template <class World>
jet_walls add_jet_walls(World& w, const jet_parameters& p, double deposit_height, const jet_materials& m) {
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
                                                          .radius = R, .length = canon_length - clearance},
                             steel);
  w.set_wall_enabled(walls.canon_flight, false);
  walls.floor = w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, steel);
  walls.target = w.add(boundaries::plane<double>{.point = {0, 0, -p.standoff}, .normal = {0, 0, 1}}, m.target);
  w.set_wall_enabled(walls.target, false);
  return walls;
}

// Step 3: gravity settling on the floor until KE < settle_energy_ratio · Σ m g H_deposit; then
// the sample height H_s = bed_height() and volume V = S H_s.
template <class World, class BedHeight>
void settle(World& w, jet_run& run, double deposit_height, BedHeight&& bed_height) {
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
  run.settle_seconds = seconds_since(t_settle);
  run.sample.height = bed_height();
  run.sample.volume = run.canon_area * run.sample.height;
}

// Step 4 on the world: water beads get the density of eq. M and the "equivalent fluid"
// friction with everything; abrasive beads the garnet density; λ̄ from the (volume-equivalent)
// radii, one per body slot.
template <class World>
void apply_phases(World& w, jet_run& run, const jet_materials& m, std::span<const double> radii) {
  const jet_parameters& p = run.parameters;
  const auto water = w.add_material({.density = run.sample.phases.water_bead_density});
  for (const auto other : {m.settling, m.abrasive, m.steel, m.target, water})
    w.set_interaction(water, other, {.friction = p.water_friction, .restitution = 0.0});
  if (p.target_friction)
    for (const auto bead : {water, m.abrasive})
      w.set_interaction(bead, m.target, {.friction = *p.target_friction, .restitution = 0.0});
  for (std::size_t i = 0; i < w.body_count(); ++i)
    w.set_body_material(i, run.sample.phases.is_abrasive[i] ? m.abrasive : water);
  double lambda_sum = 0;
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    const double mass = 1 / w.bodies().inverse_mass[i];
    lambda_sum += 1 / drag::quadratic::inverse_length(radii[i], mass, w.parameters().drag);
  }
  run.sample.mean_drag_length = lambda_sum / double(w.body_count());
}

// Steps 5–7, shared by the sphere and the polyhedral jets: floor removed, target in place,
// every bead at (0, 0, −v0) without spin, then the flight onto the target, sensed ring by ring;
// sinks keep the cost bounded. r_min, r_max: smallest and largest (volume-equivalent) radius.
template <class World, class Progress, class Observer>
void launch_and_fly(World& w, jet_run& run, const jet_walls& walls, std::uint64_t seed_solver, double r_min,
                    double r_max, Progress&& progress, Observer&& observer) {
  const jet_parameters& p = run.parameters;
  const double v0 = run.exit_velocity;
  w.set_wall_enabled(walls.floor, false);
  w.set_wall_enabled(walls.canon_settling, false);
  w.set_wall_enabled(walls.canon_flight, p.canon_in_flight);
  w.set_wall_enabled(walls.target, true);
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    w.bodies().velocity[i] = {0, 0, -v0};
    w.bodies().angular_velocity[i].setZero();
  }
  w.bodies_changed();
  w.parameters().solver = {.tolerance = p.tolerance, .sweeps_per_check = p.sweeps_per_check,
                           .max_checks = p.max_checks, .seed = seed_solver};
  run.time_step = p.time_step > 0 ? p.time_step : p.displacement_fraction * r_min / v0;
  const double end_time = p.end_time > 0 ? p.end_time : (p.standoff + 2.5 * run.sample.height) / v0;

  const auto t_flight = std::chrono::steady_clock::now();
  run.sensor.emplace(walls.target, vec3<double>{0, 0, -p.standoff}, p.rings, p.canon_diameter);
  jet_sinks sinks(p, v0, r_max);
  run.flight.energy_start = w.kinetic_energy() + w.potential_energy();
  const auto steps = static_cast<std::uint64_t>(std::llround(end_time / run.time_step));
  const std::uint64_t progress_every = std::max<std::uint64_t>(1, steps / 50);
  for (std::uint64_t k = 0; k < steps && w.body_count() > 0; ++k) {
    if (k % progress_every == 0) progress(double(k) / double(steps));
    step_report r = w.step(run.time_step);
    const auto t_obs = std::chrono::steady_clock::now();
    (*run.sensor)(w, r);
    observer(std::as_const(w), std::as_const(r));
    run.beads_removed += sinks.apply(w);
    r.observer_seconds = seconds_since(t_obs);
    run.flight.add(r);
  }
  progress(1.0);
  run.flight_seconds = seconds_since(t_flight);
  run.flight.energy_end = w.kinetic_energy() + w.potential_energy();
}
}  // namespace detail

/// No progress reporting.
struct no_progress {
  void operator()(double) const noexcept {}
};

/// Steps 1–7: prepares the sample and runs the jet onto the target. O(N) per step.
/// `progress(fraction)` is called about every 2 % of the flight (e.g. to draw a progress line);
/// `observer(world, report)` after every flight step (e.g. an io::vtk_writer).
template <class Progress = no_progress, class Observer = null_observer>
[[nodiscard]] jet_run run_jet(const jet_parameters& p, Progress&& progress = {}, Observer&& observer = {}) {
  jet_run run = detail::start_run(p);
  const double R = p.canon_diameter / 2;
  split_mix64 seeds(p.seed);
  const std::uint64_t seed_granulometry = seeds(), seed_deposit = seeds(), seed_solver = seeds(), seed_phases = seeds();

  // 1. Granulometry: draw beads until their volume fills φ = 0.6 of the intended column.
  const auto t_deposit = std::chrono::steady_clock::now();
  const std::vector<double> radii = detail::draw_radii(p, run.canon_area, seed_granulometry);
  run.sample.beads_requested = radii.size();

  // 2. Geometric deposit in the canon on the floor z = 0.
  const deposit_result deposit = deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = seed_deposit});
  run.sample.dropped = deposit.dropped.size();
  run.sample.deposit_packing_fraction = deposit.packing_fraction;
  run.deposit_seconds = detail::seconds_since(t_deposit);

  // 3. World, walls and gravity settling with NSCD (drag acts past the exit plane only).
  world<jet_config> w{detail::jet_world_definition<world<jet_config>>(p, seed_solver)};
  const detail::jet_materials materials = detail::add_jet_materials(w, p);
  const detail::jet_walls walls = detail::add_jet_walls(w, p, deposit.bed_height, materials);
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (std::isnan(deposit.centres[i].x())) continue;
    w.add_body({radii[i]}, {.position = deposit.centres[i], .material = materials.settling});
    r_min = std::min(r_min, radii[i]);
    r_max = std::max(r_max, radii[i]);
  }
  run.sample.beads = w.body_count();
  require(run.sample.beads > 0, "moreau::jet::run_jet", "the deposit placed no bead; beads requested",
          run.sample.beads_requested);
  detail::settle(w, run, deposit.bed_height, [&] {
    double h = 0;
    for (std::size_t i = 0; i < w.body_count(); ++i)
      h = std::max(h, w.bodies().position[i].z() + w.bodies().shape[i].radius);
    return h;
  });
  double bead_volume = 0;
  std::vector<double> kept_radii;
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    kept_radii.push_back(w.bodies().shape[i].radius);
    bead_volume += w.bodies().shape[i].volume();
  }
  run.sample.packing_fraction = bead_volume / run.sample.volume;

  // 4. Phases: abrasive beads at random to Cv, water beads at the corrected density (eq. M).
  run.sample.phases = assign_phases(kept_radii, run.sample.volume,
                                    {.abrasive_volume_ratio = p.abrasive_volume_ratio,
                                     .abrasive_density = p.abrasive_density,
                                     .water_density = p.water_density,
                                     .seed = seed_phases});
  detail::apply_phases(w, run, materials, kept_radii);

  detail::launch_and_fly(w, run, walls, seed_solver, r_min, r_max, progress, observer);
  return run;
}

/// Step 8–9 of one run: plateau window, ring pressures, Gaussian fit with F forced (ring 0 out),
/// the predictors of eq. 5 and of mass conservation, the momentum balance, the window sensitivity.
struct jet_result {
  post::plateau_window window{};           ///< stabilized window of F(t) (find_plateau, ±10 % band)
  post::ring_pressure_profile profile{};   ///< P̄_i and F̄ over the window
  post::gaussian_fit_result fit{};         ///< rG, Pmax, correlation
  double mixture_density = 0;              ///< ρ_mix of the sample [kg/m³]
  double force_eq5 = 0;                    ///< ρ_mix S v0² exp(−2h/λ̄) [N]
  double force_mass_conservation = 0;      ///< ρ_mix S v0² exp(−h/λ̄) [N]
  double momentum_balance = 0;             ///< F̄ / (ρ_mix S v0 · v0 exp(−h/λ̄)) [-]
  post::window_sensitivity_report gaussian_radius_sensitivity{};  ///< rG with the window ±30 %
  post::window_sensitivity_report peak_pressure_sensitivity{};    ///< Pmax with the window ±30 %
};

/// How the stabilized window is found on F(t) of a jet run. F per step is a sum of single
/// bead impacts (a few hundred beads: ±20 % noise over a microsecond), so it is smoothed over
/// several bead transit times d̄/v0 before the flatness test, and only the part above
/// `active_fraction` of its maximum is eligible: otherwise the long tail of a few beads resting
/// on the target would be the "longest flat run". The profile is then averaged over the raw
/// impulses of the window; window_sensitivity reports how much rG and Pmax move with it.
/// The search starts once the footprint has formed, `formation_jet_radii` canon radii of jet
/// travel (R/v0 each) after the first contact with the target. Before, the impact is a
/// transient: the first step stops at once the whole column of beads in contact behind the
/// front (rigid contacts carry the impulse through it in one step), and the footprint then
/// widens from the ballistic disc to its steady width, which it reaches after about 3.4 R/v0
/// (docs/model.md §3.1; the paper's own window at h = 0 starts as late).
struct window_rule {
  double transit_times = 6.0;        ///< moving average length in bead transits d̄/v0 (≈ 3.4 µs by default) [-]
  double formation_jet_radii = 3.5;  ///< steps before first impact + this × R/v0 are left out [-]
  double relative_band = 0.15;       ///< the smoothed F stays within ±15 % of one level [-]
  double active_fraction = 0.25;     ///< F_smoothed must exceed this × its maximum (centred average) [-]
};

[[nodiscard]] inline jet_result analyze(const jet_run& run, const window_rule& rule = {},
                                        const post::gaussian_fit_parameters& fit = {}) {
  const target_sensor& sensor = *run.sensor;
  require(sensor.step_count() >= 2, "moreau::jet::analyze", "the run recorded too few steps", sensor.step_count());
  jet_result out;
  const double mean_diameter = 0.5 * (run.parameters.bead_diameter_min + run.parameters.bead_diameter_max);
  const auto samples = static_cast<std::size_t>(
      std::max(1.0, std::round(rule.transit_times * mean_diameter / (run.exit_velocity * run.time_step))));
  // The search runs on the steps after the footprint has formed (a sub-series, so that no
  // moving average mixes the transient in), with the inactive part masked: find_plateau breaks
  // runs at non-positive samples.
  const auto formation_steps = static_cast<std::size_t>(std::round(
      rule.formation_jet_radii * 0.5 * run.parameters.canon_diameter / (run.exit_velocity * run.time_step)));
  const std::span<const double> forces = sensor.forces();
  std::size_t first_impact = 0;
  while (first_impact < forces.size() && !(forces[first_impact] > 0)) ++first_impact;
  const std::size_t formed = std::min(forces.size(), first_impact + formation_steps);
  require(forces.size() - formed >= 2, "moreau::jet::analyze",
          "the run ends before the footprint has formed (window_rule::formation_jet_radii); steps after it",
          forces.size() - formed);
  std::vector<double> masked(forces.begin() + std::ptrdiff_t(formed), forces.end());
  {
    const std::vector<double> smooth = post::centred_moving_average(masked, samples);
    const double peak = *std::max_element(smooth.begin(), smooth.end());
    require(peak > 0, "moreau::jet::analyze",
            "no force reached the target once the footprint had formed (window_rule::formation_jet_radii); peak force",
            peak);
    for (std::size_t i = 0; i < masked.size(); ++i)
      if (smooth[i] < rule.active_fraction * peak) masked[i] = 0.0;
  }
  const std::span<const double> times = std::span(sensor.times()).subspan(formed);
  out.window = post::find_plateau(times, masked, {.moving_average_samples = samples, .relative_band = rule.relative_band});
  out.window.first += formed;
  out.window.last += formed;
  // The sensor stamps each step at its end; the window covers the steps first..last.
  const double t_a = sensor.times()[out.window.first] - run.time_step;
  const double t_b = sensor.times()[out.window.last];
  out.profile = sensor.profile(t_a, t_b);
  out.fit = post::fit_gaussian(out.profile, fit);
  out.mixture_density = run.sample.phases.mixture_density;
  const double lambda = run.sample.mean_drag_length, h = run.parameters.standoff, v0 = run.exit_velocity;
  out.force_eq5 = post::jet_force_eq5(out.mixture_density, run.canon_area, v0, h, lambda);
  out.force_mass_conservation = post::jet_force_mass_conservation(out.mixture_density, run.canon_area, v0, h, lambda);
  out.momentum_balance = out.profile.mean_force / out.force_mass_conservation;
  const double t_min = sensor.times().front() - run.time_step, t_max = sensor.times().back();
  const auto fit_on = [&](double a, double b) { return post::fit_gaussian(sensor.profile(a, b), fit); };
  out.gaussian_radius_sensitivity = post::window_sensitivity(
      t_a, t_b, [&](double a, double b) { return fit_on(a, b).gaussian_radius; }, 0.3, t_min, t_max);
  out.peak_pressure_sensitivity = post::window_sensitivity(
      t_a, t_b, [&](double a, double b) { return fit_on(a, b).peak_pressure; }, 0.3, t_min, t_max);
  return out;
}

/// Mean and sample standard deviation of one quantity over an ensemble.
struct spread {
  double mean = 0;
  double standard_deviation = 0;
};

/// The same point run with several seeds (MODEL.md §7: "ensembles of independent samples").
/// `pooled` is the footprint of the ensemble: the fit of the seed-averaged ring profile, with
/// jackknife standard errors; the spreads are those of the per-seed values, for the noise of
/// one run.
struct ensemble_result {
  std::vector<jet_result> runs;
  post::pooled_footprint pooled{};
  spread force, gaussian_radius, peak_pressure, correlation_percent;
};

/// Pooled footprint and per-seed spreads of analysed runs of one point.
[[nodiscard]] inline ensemble_result summarize_ensemble(std::vector<jet_result> runs,
                                                        const post::gaussian_fit_parameters& fit = {}) {
  require(!runs.empty(), "moreau::jet::summarize_ensemble", "needs at least one run; count", runs.size());
  ensemble_result e;
  e.runs = std::move(runs);
  std::vector<post::ring_pressure_profile> profiles;
  for (const auto& r : e.runs) profiles.push_back(r.profile);
  e.pooled = post::pool_profiles(profiles, fit);
  const auto stats = [&](auto field) {
    spread s;
    for (const auto& r : e.runs) s.mean += field(r) / double(e.runs.size());
    if (e.runs.size() > 1) {
      double ss = 0;
      for (const auto& r : e.runs) ss += (field(r) - s.mean) * (field(r) - s.mean);
      s.standard_deviation = std::sqrt(ss / double(e.runs.size() - 1));
    }
    return s;
  };
  e.force = stats([](const jet_result& r) { return r.profile.mean_force; });
  e.gaussian_radius = stats([](const jet_result& r) { return r.fit.gaussian_radius; });
  e.peak_pressure = stats([](const jet_result& r) { return r.fit.peak_pressure; });
  e.correlation_percent = stats([](const jet_result& r) { return r.fit.correlation_percent; });
  return e;
}

[[nodiscard]] inline ensemble_result run_ensemble(jet_parameters p, std::span<const std::uint64_t> seeds) {
  require(!seeds.empty(), "moreau::jet::run_ensemble", "needs at least one seed; count", seeds.size());
  std::vector<jet_result> runs;
  for (const std::uint64_t seed : seeds) {
    p.seed = seed;
    runs.push_back(analyze(run_jet(p)));
  }
  return summarize_ensemble(std::move(runs));
}

}  // namespace moreau::jet
