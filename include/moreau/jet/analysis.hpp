// SPDX-License-Identifier: MIT
// Steps 8–9 of the AWJ model (MODEL.md §0.1): the stabilized window of F(t), the ring pressures
// over it, the Gaussian fit with F forced (ring 0 out), the predictors of eq. 5 and of mass
// conservation, the momentum balance and the window sensitivity; and the pooled footprint of an
// ensemble of runs. Works on the record of any run (jet_run.hpp), whatever its world's Config.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/jet/jet_run.hpp>
#include <moreau/jet/target_sensor.hpp>
#include <moreau/post/gaussian_fit.hpp>
#include <moreau/post/pooled_fit.hpp>
#include <moreau/post/ring_pressure.hpp>

namespace moreau::jet {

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

}  // namespace moreau::jet
