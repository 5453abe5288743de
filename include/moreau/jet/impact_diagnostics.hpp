// SPDX-License-Identifier: MIT
// What happens where the jet meets the target (issue 23): an observer that samples the beads
// every few flight steps and records, against time, the stagnant zone on the target (beads slower
// than a fraction of v0 near it: count, height, width), the axial speed on the axis against height
// above the target (the deceleration length) and the packing fraction of the jet's core against
// height (how much the jet compacts as it stops), the radial speed of the outflow along the target,
// and the jet radius in flight against distance from the exit (the share of the target force
// outside r = 2R is the target sensor's: target_sensor::force_share_outside). summarize()
// averages what lies in a time window (the footprint's plateau). fluid_limit() puts the
// footprint beside the perfect-fluid limit of MODEL.md §8.3: a continuous jet of radius R has
// its stagnation pressure ½ρv² on the axis and, as a Gaussian with F = ρSv², rG = √2 R.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/report/step_report.hpp>
#include <moreau/scene/world.hpp>

namespace moreau::jet {

/// Where and how often the impact is sampled. Geometry as in run_jet: axis along −z, exit plane
/// z = 0, target plane z = −h.
struct impact_diagnostics_parameters {
  double standoff = 10e-3;           ///< h [m]
  double canon_radius = 0.38e-3;     ///< R [m]
  double exit_velocity = 319.0;      ///< v0 [m/s]
  double mean_diameter = 0.18e-3;    ///< d̄, the unit of the height and radius bins [m]
  double stagnant_fraction = 0.05;   ///< a bead slower than this × v0 ... [-]
  double stagnant_zone_height = 2e-3;  ///< ... and lower than this above the target is stagnant [m]
  double axis_radius_fraction = 0.5;   ///< "on the axis": closer to it than this × R [-]
  double outflow_layer_diameters = 2;  ///< the outflow layer: centres lower than this × d̄ above the target [-]
  double flight_clearance_radii = 3;   ///< in flight: higher than this × R above the target (upstream of the impact) [-]
  std::size_t bins = 30;             ///< height and radius bins of width d̄/2, distance bins of h/bins [-]
  std::uint64_t every_n_steps = 10;  ///< sampling period [steps]

  void validate() const {
    constexpr const char* where = "moreau::jet::impact_diagnostics_parameters";
    require(std::isfinite(standoff) && standoff >= 0, where, "standoff must be finite and >= 0", standoff);
    require_positive(canon_radius, where, "canon_radius");
    require_positive(exit_velocity, where, "exit_velocity");
    require_positive(mean_diameter, where, "mean_diameter");
    require_positive(stagnant_fraction, where, "stagnant_fraction");
    require_positive(stagnant_zone_height, where, "stagnant_zone_height");
    require_positive(axis_radius_fraction, where, "axis_radius_fraction");
    require_positive(outflow_layer_diameters, where, "outflow_layer_diameters");
    require(bins > 0, where, "bins must be > 0", bins);
    require(every_n_steps > 0, where, "every_n_steps must be > 0", every_n_steps);
  }
  /// Height and radius bins [m].
  [[nodiscard]] double bin_width() const noexcept { return 0.5 * mean_diameter; }
  /// Distance-from-exit bins: the stand-off in `bins` parts, d̄ at least [m].
  [[nodiscard]] double distance_bin_width() const noexcept {
    return std::max(mean_diameter, standoff / double(bins));
  }
};

/// One sample of the impact region.
struct impact_sample {
  double time = 0;                      ///< t at the end of the sampled step [s]
  std::size_t stagnant_count = 0;       ///< beads of the stagnant zone [-]
  double stagnant_height = 0;           ///< highest bead top of the zone above the target [m]
  double stagnant_width = 0;            ///< largest bead-edge distance of the zone from the axis [m]
  std::vector<double> axis_speed_sum;   ///< Σ −v_z on the axis per height bin [m/s]
  std::vector<std::size_t> axis_count;  ///< beads per height bin [-]
  std::vector<double> core_volume;      ///< Σ bead volume with the centre in the core r < axis_radius_fraction R, per height bin of d̄ [m³]
  std::vector<double> outflow_speed_sum;   ///< Σ v_r in the outflow layer per radius bin [m/s]
  std::vector<std::size_t> outflow_count;  ///< beads per radius bin [-]
  std::vector<double> flight_r2_sum;       ///< Σ r² of flying beads per distance-from-exit bin [m²]
  std::vector<double> flight_r_max;        ///< max r + radius per distance bin [m]
  std::vector<std::size_t> flight_count;   ///< beads per distance bin [-]
};

/// What the samples of a window give, and the footprint beside the fluid limit.
struct impact_summary {
  double window_begin = 0, window_end = 0;  ///< [s]
  std::size_t samples = 0;                  ///< samples in the window [-]
  double stagnant_count = 0;                ///< mean bead count of the stagnant zone [-]
  double stagnant_height = 0;               ///< mean height of the zone [m]
  double stagnant_width = 0;                ///< mean half-width of the zone [m]
  std::vector<double> height;               ///< bin centres above the target [m]
  std::vector<double> axis_speed_ratio;     ///< ⟨−v_z⟩/v0 on the axis; NaN where no bead [-]
  double deceleration_length = 0;           ///< lowest height at which ⟨−v_z⟩/v0 ≥ 0.9, scanning down from above [m]
  std::vector<double> core_height;          ///< centres of the core bins above the target, width d̄ [m]
  std::vector<double> core_packing;         ///< packing fraction of the core r < axis_radius_fraction R, by centres [-]
  std::vector<double> radius;               ///< bin centres from the axis [m]
  std::vector<double> outflow_speed_ratio;  ///< ⟨v_r⟩/v0 in the outflow layer; NaN where no bead [-]
  std::vector<double> distance;             ///< bin centres below the exit [m]
  std::vector<double> flight_radius;        ///< √(2⟨r²⟩) of the flying beads (R for a uniform disc of beads) [m]
  std::vector<double> flight_radius_max;    ///< outermost bead edge [m]
};

/// The footprint beside the perfect-fluid limit (MODEL.md §8.3).
struct fluid_limit_ratios {
  double gaussian_radius_ratio = 0;  ///< rG / (√2 R) [-]
  double peak_pressure_ratio = 0;    ///< Pmax / (½ ρ_mix v²) [-]
};

[[nodiscard]] inline fluid_limit_ratios fluid_limit(double gaussian_radius, double peak_pressure, double jet_radius,
                                                    double mixture_density, double speed) {
  return {gaussian_radius / (std::sqrt(2.0) * jet_radius), peak_pressure / (0.5 * mixture_density * speed * speed)};
}

class impact_diagnostics {
 public:
  explicit impact_diagnostics(const impact_diagnostics_parameters& p) : p_(p) { p_.validate(); }

  template <class World> void operator()(const World& w, const step_report&) {
    if (step_++ % p_.every_n_steps != 0) return;
    const auto& b = w.bodies();
    const double target = -p_.standoff, v0 = p_.exit_velocity, bin = p_.bin_width();
    const std::size_t n = p_.bins;
    impact_sample s;
    s.time = w.time();
    s.axis_speed_sum.assign(n, 0.0);
    s.axis_count.assign(n, 0);
    s.core_volume.assign(n, 0.0);
    s.outflow_speed_sum.assign(n, 0.0);
    s.outflow_count.assign(n, 0);
    s.flight_r2_sum.assign(n, 0.0);
    s.flight_r_max.assign(n, 0.0);
    s.flight_count.assign(n, 0);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const vec3<double> x = b.position[i].template cast<double>();
      const vec3<double> v = b.velocity[i].template cast<double>();
      const double radius = double(w.bounding_radius(i));
      const double r = std::hypot(x.x(), x.y());
      const double above = x.z() - target;  // centre height above the target
      if (above < p_.stagnant_zone_height && v.norm() < p_.stagnant_fraction * v0) {
        ++s.stagnant_count;
        s.stagnant_height = std::max(s.stagnant_height, above + radius);
        s.stagnant_width = std::max(s.stagnant_width, r + radius);
      }
      if (r < p_.axis_radius_fraction * p_.canon_radius) {
        if (const auto k = std::size_t(above / bin); above >= 0 && k < n) {
          s.axis_speed_sum[k] += -v.z();
          ++s.axis_count[k];
        }
        if (const auto k = std::size_t(above / p_.mean_diameter); above >= 0 && k < n)
          s.core_volume[k] += 4.0 / 3.0 * math::pi<double> * radius * radius * radius;
      }
      if (above < p_.outflow_layer_diameters * p_.mean_diameter && r > 0) {
        if (const auto k = std::size_t(r / bin); k < n) {
          s.outflow_speed_sum[k] += (x.x() * v.x() + x.y() * v.y()) / r;
          ++s.outflow_count[k];
        }
      }
      const double below_exit = -x.z();
      if (below_exit >= 0 && above > p_.flight_clearance_radii * p_.canon_radius) {
        if (const auto k = std::size_t(below_exit / p_.distance_bin_width()); k < n) {
          s.flight_r2_sum[k] += r * r;
          s.flight_r_max[k] = std::max(s.flight_r_max[k], r + radius);
          ++s.flight_count[k];
        }
      }
    }
    samples_.push_back(std::move(s));
  }

  [[nodiscard]] const std::vector<impact_sample>& samples() const noexcept { return samples_; }
  [[nodiscard]] const impact_diagnostics_parameters& parameters() const noexcept { return p_; }

  /// Averages of the samples whose time lies in [t_begin, t_end].
  [[nodiscard]] impact_summary summarize(double t_begin, double t_end) const {
    impact_summary out;
    out.window_begin = t_begin;
    out.window_end = t_end;
    const std::size_t n = p_.bins;
    const double bin = p_.bin_width();
    std::vector<double> axis(n, 0.0), outflow(n, 0.0), r2(n, 0.0), rmax(n, 0.0), core(n, 0.0);
    std::vector<std::size_t> axis_n(n, 0), outflow_n(n, 0), flight_n(n, 0);
    std::vector<double> rmax_n(n, 0.0);
    for (const auto& s : samples_) {
      if (s.time < t_begin || s.time > t_end) continue;
      ++out.samples;
      out.stagnant_count += double(s.stagnant_count);
      out.stagnant_height += s.stagnant_height;
      out.stagnant_width += s.stagnant_width;
      for (std::size_t k = 0; k < n; ++k) {
        axis[k] += s.axis_speed_sum[k];
        axis_n[k] += s.axis_count[k];
        core[k] += s.core_volume[k];
        outflow[k] += s.outflow_speed_sum[k];
        outflow_n[k] += s.outflow_count[k];
      }
    }
    // The flight radius is taken over the whole run: upstream of the impact the jet is in flight
    // before and during the window alike.
    for (const auto& s : samples_)
      for (std::size_t k = 0; k < n; ++k) {
        r2[k] += s.flight_r2_sum[k];
        flight_n[k] += s.flight_count[k];
        if (s.flight_count[k] > 0) {
          rmax[k] += s.flight_r_max[k];
          rmax_n[k] += 1;
        }
      }
    if (out.samples > 0) {
      out.stagnant_count /= double(out.samples);
      out.stagnant_height /= double(out.samples);
      out.stagnant_width /= double(out.samples);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN(), v0 = p_.exit_velocity;
    const double core_radius = p_.axis_radius_fraction * p_.canon_radius;
    const double core_bin_volume = math::pi<double> * core_radius * core_radius * p_.mean_diameter;
    out.deceleration_length = nan;
    for (std::size_t k = 0; k < n; ++k) {
      out.height.push_back((double(k) + 0.5) * bin);
      out.core_height.push_back((double(k) + 0.5) * p_.mean_diameter);
      out.core_packing.push_back(out.samples ? core[k] / (double(out.samples) * core_bin_volume) : nan);
      out.axis_speed_ratio.push_back(axis_n[k] ? axis[k] / double(axis_n[k]) / v0 : nan);
      out.radius.push_back((double(k) + 0.5) * bin);
      out.outflow_speed_ratio.push_back(outflow_n[k] ? outflow[k] / double(outflow_n[k]) / v0 : nan);
      out.distance.push_back((double(k) + 0.5) * p_.distance_bin_width());
      out.flight_radius.push_back(flight_n[k] ? std::sqrt(2 * r2[k] / double(flight_n[k])) : nan);
      out.flight_radius_max.push_back(rmax_n[k] > 0 ? rmax[k] / rmax_n[k] : nan);
    }
    for (std::size_t k = n; k-- > 0;) {
      if (!(out.axis_speed_ratio[k] >= 0.9)) {
        if (std::isnan(out.axis_speed_ratio[k])) continue;
        out.deceleration_length = out.height[k] + 0.5 * bin;
        break;
      }
    }
    return out;
  }

  /// The samples and the summary as CSV tables.
  void write_history_csv(std::ostream& os) const {
    os << "t_us,stagnant_count,stagnant_height_mm,stagnant_width_mm\n";
    for (const auto& s : samples_)
      os << s.time * 1e6 << ',' << s.stagnant_count << ',' << s.stagnant_height * 1e3 << ',' << s.stagnant_width * 1e3
         << '\n';
  }
  static void write_profiles_csv(std::ostream& os, const impact_summary& s) {
    os << "bin,height_mm,axis_speed_ratio,radius_mm,outflow_speed_ratio,distance_from_exit_mm,flight_radius_mm,"
          "flight_radius_max_mm,core_height_mm,core_packing\n";
    for (std::size_t k = 0; k < s.height.size(); ++k)
      os << k << ',' << s.height[k] * 1e3 << ',' << s.axis_speed_ratio[k] << ',' << s.radius[k] * 1e3 << ','
         << s.outflow_speed_ratio[k] << ',' << s.distance[k] * 1e3 << ',' << s.flight_radius[k] * 1e3 << ','
         << s.flight_radius_max[k] * 1e3 << ',' << s.core_height[k] * 1e3 << ',' << s.core_packing[k] << '\n';
  }

 private:
  impact_diagnostics_parameters p_;
  std::uint64_t step_ = 0;
  std::vector<impact_sample> samples_;
};

}  // namespace moreau::jet
