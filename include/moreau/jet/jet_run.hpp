// SPDX-License-Identifier: MIT
// The numbers of one AWJ run (MODEL.md §7) and the record a run leaves: the sample it prepared,
// its launch and the target sensor's data. Any world Config runs with them (abrasive_jet.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/drag/canon_stream.hpp>
#include <moreau/jet/phases.hpp>
#include <moreau/jet/target_sensor.hpp>
#include <moreau/post/ring_pressure.hpp>
#include <moreau/report/run_report.hpp>

namespace moreau::jet {

/// The garnet grains of a Config with polyhedra: hulls of random points on an ellipsoid
/// (shapes::random_grain) of each abrasive bead's volume-equivalent diameter.
struct grain_shape {
  int vertex_count = 20;        ///< points drawn per grain, ≥ 4; more = rounder [-]
  double aspect_middle = 0.8;   ///< middle / long semi-axis, in (0, 1] [-]
  double aspect_short = 0.6;    ///< short / long semi-axis, in (0, 1] [-]
};

/// The launch by the water stream in the tube (jet/canon_flow.hpp; a Config with
/// `launch = jet::canon_flow_launch`): the settled sample starts `tube_length` upstream of the
/// exit and is carried out by the stream, whose mean speed is the launch velocity v0.
struct canon_flow_parameters {
  double tube_length = 20e-3;             ///< L_t, exit plane to the sample's lowest point [m]; real tubes 50–100 mm
  drag::stream_profile profile = drag::stream_profile::power_law;  ///< u(r) across the bore
  double exponent = 7.0;                  ///< n of the power law u ∝ (1 − r/R)^(1/n) [-]
  double entry_speed = 0.0;               ///< the beads' speed along the axis at the start (mixing chamber) [m/s]
  double water_drag_coefficient = 0.44;   ///< C_d,w of a bead in the stream [-]
  int exit_rings = 8;                     ///< rings of the bore for the abrasive's radial distribution at the exit [-]
  double max_time_factor = 20.0;          ///< the flight stops at this × (L_t + h + H_s)/v0 even if beads remain in the tube [-]

  void validate(const char* where) const {
    require_positive(tube_length, where, "canon_flow.tube_length");
    require(std::isfinite(exponent) && exponent >= 1, where, "canon_flow.exponent must be finite and >= 1", exponent);
    require(std::isfinite(entry_speed) && entry_speed >= 0, where, "canon_flow.entry_speed must be finite and >= 0",
            entry_speed);
    require_positive(water_drag_coefficient, where, "canon_flow.water_drag_coefficient");
    require(exit_rings >= 1 && exit_rings <= 1000, where, "canon_flow.exit_rings must lie in [1, 1000]", exit_rings);
    require(std::isfinite(max_time_factor) && max_time_factor >= 2, where,
            "canon_flow.max_time_factor must be finite and >= 2", max_time_factor);
  }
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
  bool record_impacts = false;           ///< keep every abrasive bead's first contact with the target (erosion, jet/erosion.hpp) [-]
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
  /// Long flights (io/checkpoint.hpp): the world and the sensor's history are written to
  /// checkpoint_file every checkpoint_every flight steps (0 = never); a run given restart_file
  /// prepares the same sample again, then continues the flight from that checkpoint, bit for bit.
  std::string checkpoint_file;
  std::uint64_t checkpoint_every = 0;  ///< [-]
  std::string restart_file;
  // Abrasive shape (a Config whose shape set holds polyhedra only)
  grain_shape grains{};                  ///< the garnet grains' hulls (shapes::random_grain)
  canon_flow_parameters canon_flow{};    ///< the launch by the stream, for a Config with canon_flow_launch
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
    require(checkpoint_every == 0 || !checkpoint_file.empty(), where,
            "checkpoint_every needs a checkpoint_file; checkpoint_every", checkpoint_every);
    canon_flow.validate(where);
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

/// A bead's first crossing of the exit plane, in a launch by the stream.
struct exit_crossing {
  std::uint64_t id = 0;      ///< the body's id [-]
  std::uint8_t abrasive = 0; ///< 1 for a garnet bead [-]
  double time = 0;           ///< t of the crossing (linear between the two step ends) [s]
  double radius = 0;         ///< distance from the axis there [m]
  double axial_speed = 0;    ///< along the flow, at the step end after the crossing [m/s]
};

/// What a launch by the stream measured at the exit plane (jet/canon_flow.hpp).
struct exit_record {
  std::vector<exit_crossing> crossings;  ///< in crossing order
  std::size_t beads_not_exited = 0;      ///< still upstream of the exit when the flight ended [-]
  double last_exit_time = 0;             ///< the last crossing [s]
};

/// An abrasive bead's impact on the target: its first step in contact, with the velocity it came
/// in with (the step before).
struct target_impact {
  double time = 0;              ///< end of the step the contact appeared in [s]
  double x = 0, y = 0;          ///< the bead's centre, from the jet axis [m]
  double normal_speed = 0;      ///< towards the target, > 0 for an impact [m/s]
  double tangential_speed = 0;  ///< along the target [m/s]
  double mass = 0;              ///< [kg]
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
  std::uint64_t resumed_from_step = 0;  ///< the flight step a restart continued from (0: from launch) [-]
  std::uint64_t steps_in_process = 0;   ///< flight steps this process took (after a restart: the rest) [-]
  double deposit_seconds = 0, settle_seconds = 0, flight_seconds = 0;  ///< wall time per phase [s]
  std::optional<target_sensor> sensor; ///< rings and F(t)
  std::optional<exit_record> exit;     ///< with a launch by the stream: the beads at the exit plane
  std::optional<std::vector<target_impact>> impacts;  ///< with record_impacts: in time order
};


}  // namespace moreau::jet
