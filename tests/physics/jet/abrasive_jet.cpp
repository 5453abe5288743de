// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <utility>
#include <vector>

#include <moreau/jet.hpp>

using namespace moreau;

// Eq. M: with the corrected water-bead density the sample's mean density is exactly
// Cv ρ_ab + (1 − Cv) ρ_w, and the abrasive subset keeps the parent granulometry (KS test).
TEST_CASE("phase assignment: mixture density exact, abrasive granulometry = parent", "[jet][phases]") {
  const auto d = generation::sample_diameters(generation::uniform_by_number{0.12e-3, 0.24e-3}, 4000, 5);
  std::vector<double> radii;
  double bead_volume = 0;
  for (const double x : d) {
    radii.push_back(x / 2);
    bead_volume += math::pi<double> / 6 * x * x * x;
  }
  const double V = bead_volume / 0.6;  // φ = 0.6
  const double one_bead = math::pi<double> / 6 * std::pow(0.24e-3, 3) / V;  // the granularity of Cv
  for (const double cv : {0.0, 0.01, 0.05, 0.2}) {
    CAPTURE(cv);
    const auto a = jet::assign_phases(radii, V, {.abrasive_volume_ratio = cv, .seed = 3});
    CHECK(a.achieved_volume_ratio == Approx(cv).margin(0.5 * one_bead));  // the closest draw
    double mass = 0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
      const double v = 4.0 / 3.0 * math::pi<double> * std::pow(radii[i], 3);
      mass += v * (a.is_abrasive[i] ? 4100.0 : a.water_bead_density);
    }
    CHECK(mass / V == Approx(a.achieved_volume_ratio * 4100 + (1 - a.achieved_volume_ratio) * 1000).epsilon(1e-12));
    // A random subset passes the 5 % KS test 95 % of the time; a biased pick (say, the large
    // beads first) would give a distance of several critical values.
    CHECK(a.ks_distance < 1.5 * std::max(a.ks_critical, 1e-300) + (cv == 0.0 ? 1.0 : 0.0));
    if (cv == 0.0) CHECK(a.water_bead_density == Approx(1000.0 / 0.6).epsilon(1e-12));
  }
  CHECK_THROWS_AS(jet::assign_phases(radii, V, {.abrasive_volume_ratio = 1.2}), moreau::error);
}

// The jet's impulse on the target is the momentum it arrives with (e = 0: nothing bounces), and
// falls with h as the quadratic drag of every bead predicts (MODEL.md eq. 3): Σ m_k v0
// exp(−h/λ_k), contacts in flight only passing momentum between beads. Short column (1.5 mm),
// seeds 1–3 at h = 0 and 10 mm: J / (Σ m_k v0 e^{−h/λ_k}) = 0.994–0.998 (the rest is the
// downward momentum left in the beads still sliding on the target when the run ends), so the
// bounds are 0.99 and 1 + 5e-4 (no momentum is created: gravity adds 5e-5 over the flight).
// The mean J/(M v0) falls from h = 0 to 10 mm by 0.89 % against 1.02 % predicted, and the test
// asks for more than half the predicted fall: one seed's noise is 0.15 %.
TEST_CASE("the jet's impulse on the target is its momentum at arrival, and falls with h as drag predicts",
          "[jet][physics]") {
  double mean_impulse[2] = {0, 0}, mean_predicted[2] = {0, 0};
  const double standoffs[2] = {0.0, 10e-3};
  for (int k = 0; k < 2; ++k)
    for (const std::uint64_t seed : {1, 2, 3}) {
      jet::jet_parameters p;
      p.column_height = 1.5e-3;
      p.standoff = standoffs[k];
      p.seed = seed;
      double mass = 0, arriving = 0;
      bool first = true;
      const auto weigh = [&](const world<jet::jet_config>& w, const step_report&) {
        if (!std::exchange(first, false))
          return;
        for (std::size_t i = 0; i < w.body_count(); ++i) {
          const double m = 1 / w.bodies().inverse_mass[i];
          mass += m;
          arriving += m * std::exp(-p.standoff * drag::quadratic::inverse_length(w.bodies().shape[i].radius, m,
                                                                                  w.parameters().drag));
        }
      };
      const auto run = jet::run_jet(p, jet::no_progress{}, weigh);
      double impulse = 0;
      for (const double f : run.sensor->forces()) impulse += f * run.time_step;
      const double ratio = impulse / (arriving * run.exit_velocity);
      INFO("h " << p.standoff << " seed " << seed << " J/(M v0) " << impulse / (mass * run.exit_velocity)
                << " predicted " << arriving / mass << " ratio " << ratio);
      CHECK(ratio > 0.99);
      CHECK(ratio < 1.0005);
      CHECK(run.flight.unconverged_steps == 0);
      // The deposit's packing: 0.506–0.509 over seeds 1–3 (the rough top of so short a column
      // counts in H_s; 0.528 at the reference column); a deposit with overlaps would exceed the
      // random close packing 0.64, one with holes fall far below 0.5.
      CHECK(run.sample.packing_fraction > 0.45);
      CHECK(run.sample.packing_fraction < 0.64);
      // At h = 0 the front starts on the target at v0, so the first step moves it by the θ = 0.5
      // half step, ½ v0 Δt, into the plane (measured 0.0097 r at v0 Δt = 0.02 r_min, 0.0048 r at
      // 0.01 r_min); past the first step contacts are resolved as at h > 0.
      CHECK(run.flight.max_interpenetration < (p.standoff > 0 ? 1e-3 : 0.55 * p.displacement_fraction));
      mean_impulse[k] += impulse / (mass * run.exit_velocity) / 3;
      mean_predicted[k] += arriving / mass / 3;
    }
  const double predicted_fall = mean_predicted[0] - mean_predicted[1];
  INFO("fall of J/(M v0) " << mean_impulse[0] - mean_impulse[1] << " predicted " << predicted_fall);
  CHECK(mean_impulse[0] - mean_impulse[1] > 0.5 * predicted_fall);
}

// h = 0: the target is at the exit plane and the canon is withdrawn at launch (docs/model.md),
// so the jet is free and the force stays at the momentum flux. One sample of a 2.5 mm column
// scatters widely: over seeds 1–12 one run's balance spread 0.81–1.35 (mean 0.97, SD 0.14), so
// the mean of three has a standard error of 0.08, and the bounds are 4 of them around 1. The
// canon left in place over the target (--canon-in-flight 1 with a one-bead slit) clogs: F fell
// below 5 N within 10 µs, a balance near 0.1. The steady window lasts (0.36–0.81) × the
// formation time over seeds 1–12 (mean 0.61, SD 0.13, measured with two deposit searches, 24
// runs): the mean of three has a standard error of 0.073, and its bound, 0.3, is 4 of them below
// the mean. The target field VTK series has one file per written step plus the window.
TEST_CASE("the AWJ model at h = 0 does not clog, and the target field VTK series lines up", "[jet][physics]") {
  jet::jet_parameters p;
  p.column_height = 2.5e-3;
  p.standoff = 0;
  jet::jet_run run;
  jet::jet_result r;
  double balance = 0, window = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    p.seed = seed;
    run = jet::run_jet(p);
    r = jet::analyze(run);
    const double formed = 3.5 * p.canon_diameter / 2 / run.exit_velocity;  // window_rule::formation_jet_radii
    const double first_impact = run.sensor->times().front();  // the target is touched at once
    INFO("seed " << seed << " F " << r.profile.mean_force << " balance " << r.momentum_balance << " window "
                 << r.profile.window_begin << " .. " << r.profile.window_end << " first " << first_impact);
    CHECK(r.profile.window_begin >= first_impact + 0.99 * formed);
    window += (r.profile.window_end - r.profile.window_begin) / formed / 3;
    CHECK(run.flight.unconverged_steps == 0);
    // The sample checks of the former short-column test, on the same 2.5 mm column: 189–195
    // beads and φ = 0.506–0.527 over seeds 1–3.
    CHECK(run.sample.beads > 150);
    CHECK(run.sample.packing_fraction >= 0.50);
    CHECK(run.sample.packing_fraction <= 0.64);
    balance += r.momentum_balance / 3;
  }
  CHECK(balance > 0.68);
  CHECK(balance < 1.32);
  CHECK(window > 0.3);

  const auto prefix = (std::filesystem::temp_directory_path() / "moreau_target_field").string();
  const std::uint64_t every = 2000;
  const auto files = jet::write_target_field_vtk(prefix, every, run, r);
  CHECK(files == (run.sensor->step_count() + every - 1) / every + 1);
  for (std::uint64_t k = 0; k + 1 < files; ++k) {
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, "_target_%06llu.vtk", static_cast<unsigned long long>(k));
    CHECK(std::filesystem::remove(prefix + suffix));
  }
  CHECK(std::filesystem::remove(prefix + "_target_window.vtk"));
}

// Bad jet parameters are refused with the value named.
TEST_CASE("jet parameters are validated", "[jet][bad_input]") {
  jet::jet_parameters p;
  p.bead_diameter_max = 1e-3;
  CHECK_THROWS_WITH(jet::run_jet(p), Catch::Matchers::Contains("bead_diameter_max must be < canon_diameter"));
  p = {};
  p.standoff = -1e-3;
  CHECK_THROWS_WITH(jet::run_jet(p), Catch::Matchers::Contains("standoff must be finite and >= 0 (got -0.001)"));
  p = {};
  p.pressure = 0;
  CHECK_THROWS_WITH(jet::run_jet(p), Catch::Matchers::Contains("pressure must be finite and > 0 (got 0)"));
}

// Reproducibility: the same seed gives the same run bit for bit (one thread), down to every
// sample of F(t); another seed gives another sample.
TEST_CASE("the AWJ run is reproducible from its seed", "[jet][determinism]") {
  jet::jet_parameters p;
  p.column_height = 1.0e-3;
  p.standoff = 1e-3;
  p.sweeps_per_check = 10;
  const auto a = jet::run_jet(p), b = jet::run_jet(p);
  CHECK(a.sensor->forces() == b.sensor->forces());
  CHECK(a.sample.height == b.sample.height);
  p.seed = 2;
  const auto c = jet::run_jet(p);
  CHECK(c.sensor->forces() != a.sensor->forces());
}

// The Gaussian fit of a flat disc of radius R at ρv² (the ballistic limit: beads that stop one by
// one, no lateral transfer), on the rings of the reference scene, F forced.
double ballistic_gaussian_radius(const jet::jet_parameters& p, double force) {
  const post::ring_grid& g = p.rings;
  const double R = p.canon_diameter / 2;
  std::vector<double> inner, outer, pressure;
  for (std::size_t i = 0; i < g.ring_count(); ++i) {
    inner.push_back(g.inner_radius(i));
    outer.push_back(g.outer_radius(i));
    const double covered = std::clamp(R, inner.back(), outer.back());  // the part of the ring inside R
    pressure.push_back(force / (math::pi<double> * R * R) * (covered * covered - inner.back() * inner.back()) /
                       (outer.back() * outer.back() - inner.back() * inner.back()));
  }
  return post::fit_gaussian(inner, outer, pressure, force).gaussian_radius;
}

// The reference scene (MODEL.md §7, Cv = 0) over ensembles of 6 seeds at h = 10 mm and h = 0,
// each footprint the fit of its seed-averaged rings (post::pool_profiles).
// - Momentum: at h = 10 mm the pooled force is the momentum flux ρ S v0 v(h) within 5 % (MODEL.md
//   §8.2 item 5) and eq. 5 within 5 %; its standard error is 1.1 % (10 seeds: 44.93 ± 0.48 N).
// - Footprint band (a regression lock: it holds the program to its own past output): seeds 1–10
//   at h = 10 mm gave rG = 0.462 ± 0.007 mm and Pmax = 67.1 ± 2.3 MPa (standard errors),
//   seeds 11–20 0.470 ± 0.009 mm and 65.8 ± 2.6 MPa; 6 seeds have standard
//   errors of about 0.009 mm and 2.9 MPa, and the bands are 4 of them around the first means.
// - Fluid limit at h = 0 (MODEL.md §8.3; the ratio bands are regression locks): rG/(√2 R) and
//   Pmax/(½ρv0²) measured 0.867 ± 0.021
//   and 1.31 ± 0.07 on seeds 1–10, 0.909 ± 0.031 and 1.22 ± 0.07 on seeds 11–20; the bands are
//   4 standard errors of 6 seeds around the first. The physics bound that does not rest on a
//   measurement: the jet is nearer the perfect fluid than the ballistic disc,
//   rG > √(rG_fluid rG_ballistic) and Pmax < √(P_fluid P_ballistic).
// - Trend (MODEL.md §8.2): rG does not shrink from h = 0 to 10 mm beyond 3 standard errors of
//   the difference.
// - Fit quality: at h = 10 mm the pooled correlation is at least the paper's lowest, 98.5 %
//   (99.68 % on seeds 1–10 and on 11–20); at h = 0 it spreads more: 99.87 % and 98.19 % on
//   seeds 1–10 and 11–20, and on five disjoint 6-seed ensembles (seeds 1–30, awj_jet --h 0
//   --seeds 6, 2026-12-25) 98.90, 98.78, 99.89, 99.19, 99.35 %: mean 99.22 %, standard
//   deviation 0.45 %. The bound is 4 deviations below the mean, 97.4 %; a profile that is no
//   Gaussian breaks it (the ballistic disc fits at 94.7 %). The 98.5 % of the first version lay
//   within 1.6 deviations of the mean: seeds 11–20 fail it with nothing wrong.
// About 6 × 8 s + 6 × 2.5 s in Release; left out of the sanitizer run (CMakePresets.json).
TEST_CASE("default AWJ scene, 6 seeds: momentum, footprint band, fluid limit at h = 0", "[jet][physics]") {
  const std::array<std::uint64_t, 6> seeds{1, 2, 3, 4, 5, 6};
  const jet::jet_parameters reference{};
  jet::jet_parameters at_exit{};
  at_exit.standoff = 0;
  const auto far = jet::run_ensemble(reference, seeds);
  const auto near = jet::run_ensemble(at_exit, seeds);
  const auto& r10 = far.pooled;
  const auto& r0 = near.pooled;
  const auto& first = far.runs.front();
  INFO("h = 10 mm: F " << r10.profile.mean_force << " +- " << r10.force_standard_error << " N (eq. 5 "
                       << first.force_eq5 << ", mass conservation " << first.force_mass_conservation << "), rG "
                       << r10.fit.gaussian_radius << " +- " << r10.gaussian_radius_standard_error << " m, Pmax "
                       << r10.fit.peak_pressure << " +- " << r10.peak_pressure_standard_error << " Pa, correlation "
                       << r10.fit.correlation_percent << " %");
  CHECK(r10.profile.mean_force / first.force_mass_conservation == Approx(1.0).epsilon(0.05));
  CHECK(r10.profile.mean_force / first.force_eq5 == Approx(1.0).epsilon(0.05));
  // Regression lock, not physics: a band around this program's own 10-seed means (see above).
  CHECK(r10.fit.gaussian_radius == Approx(0.462e-3).margin(4 * 0.009e-3));
  CHECK(r10.fit.peak_pressure == Approx(67.1e6).margin(4 * 2.9e6));
  CHECK(r10.fit.correlation_percent >= 98.5);

  const double R = reference.canon_diameter / 2;
  const double speed = reference.launch_velocity();
  const auto fluid = jet::fluid_limit(r0.fit.gaussian_radius, r0.fit.peak_pressure, R,
                                      near.runs.front().mixture_density, speed);
  const double rg_fluid = std::sqrt(2.0) * R, p_fluid = 0.5 * near.runs.front().mixture_density * speed * speed;
  const double rg_ballistic = ballistic_gaussian_radius(reference, r0.profile.mean_force);
  const double p_ballistic = r0.profile.mean_force / (math::pi<double> * rg_ballistic * rg_ballistic);
  INFO("h = 0: F " << r0.profile.mean_force << " +- " << r0.force_standard_error << " N, rG " << r0.fit.gaussian_radius
                   << " +- " << r0.gaussian_radius_standard_error << " m (fluid " << rg_fluid << ", ballistic "
                   << rg_ballistic << "), Pmax " << r0.fit.peak_pressure << " +- " << r0.peak_pressure_standard_error
                   << " Pa (fluid " << p_fluid << ", ballistic " << p_ballistic << "), ratios "
                   << fluid.gaussian_radius_ratio << ", " << fluid.peak_pressure_ratio);
  CHECK(r0.profile.mean_force / near.runs.front().force_mass_conservation == Approx(1.0).epsilon(0.05));
  // Physics: the footprint lies between its two limits, the ballistic disc (no lateral transfer)
  // and the perfect fluid (full spreading), and in the half nearer the fluid on a log scale.
  CHECK(r0.fit.gaussian_radius > rg_ballistic);
  CHECK(r0.fit.gaussian_radius < rg_fluid);
  CHECK(r0.fit.peak_pressure > p_fluid);
  CHECK(r0.fit.peak_pressure < p_ballistic);
  CHECK(r0.fit.gaussian_radius > std::sqrt(rg_fluid * rg_ballistic));
  CHECK(r0.fit.peak_pressure < std::sqrt(p_fluid * p_ballistic));
  // Regression lock, not physics: bands around this program's own 10-seed means (see above).
  CHECK(fluid.gaussian_radius_ratio == Approx(0.867).margin(4 * 0.027));
  CHECK(fluid.peak_pressure_ratio == Approx(1.31).margin(4 * 0.09));
  CHECK(r0.fit.correlation_percent >= 97.4);
  const double difference_se = std::hypot(r0.gaussian_radius_standard_error, r10.gaussian_radius_standard_error);
  CHECK(r10.fit.gaussian_radius > r0.fit.gaussian_radius - 3 * difference_se);
}

// Eq. 5 against its mass-conservation variant, where they differ by many standard errors: with
// the air 20 times denser (24.08 kg/m³, λ̄ ≈ 43 mm) at h = 10 mm, eq. 5 (ρ S v0² e^(−2h/λ), every
// bead slowed as the one at the front) gives 29.0–29.4 N and mass conservation (ρ S v0 v(h), a
// steady stream: the flux stays, the speed drops) 36.6–36.8 N. The model is the stream: drag acts
// from the exit plane on, and the beads behind keep coming at v0. Measured, 3-seed ensembles
// (seeds 1–3, 4–6, 7–9 here and three at 12.04 kg/m³, 2026-12-25): F/F_mc = 0.986, 1.025, 1.016
// (and 1.003, 1.026, 0.986), standard deviation 0.021; F/F_eq5 = 1.245, 1.285, 1.281. The bounds
// are 4 of those deviations: F within 8.4 % of mass conservation and more than 8.4 % above eq. 5.
// About 3 × 7 s in Release.
TEST_CASE("in a strong drag the force follows mass conservation, not eq. 5", "[jet][physics]") {
  jet::jet_parameters p;
  p.air_density = 24.08;
  const auto r = jet::run_point<jet::jet_config>(p, {.seeds = 3, .jobs = 2});
  const auto& first = r.ensemble.runs.front();
  const double force = r.ensemble.pooled.profile.mean_force;
  INFO("F " << force << " N, mass conservation " << first.force_mass_conservation << " N, eq. 5 "
            << first.force_eq5 << " N");
  CHECK(force / first.force_mass_conservation == Approx(1.0).margin(4 * 0.021));
  CHECK(force / first.force_eq5 > 1 + 4 * 0.021);
}

// Trend of MODEL.md §8.2: F rises with Cv. At h = 0, Cv = 5 % raises the mixture density by
// 15.5 % and so the momentum flux; 10 seeds each: F = 45.36 ± 0.57 N at Cv = 0 and 53.78 ± 0.94
// N at 5 % (ratio 1.186 against 1.155), so the ratio must lie within 4 standard errors
// (0.026 on the ratio) of the mixture-density ratio, which a mass lost or doubled in the phase
// assignment breaks.
TEST_CASE("abrasive raises the force on the target as the mixture density", "[jet][physics]") {
  std::array<std::uint64_t, 10> seeds{};
  std::iota(seeds.begin(), seeds.end(), std::uint64_t{1});
  jet::jet_parameters water{};
  water.standoff = 0;
  jet::jet_parameters garnet = water;
  garnet.abrasive_volume_ratio = 0.05;
  const auto w = jet::run_ensemble(water, seeds);
  const auto g = jet::run_ensemble(garnet, seeds);
  const double ratio = g.pooled.profile.mean_force / w.pooled.profile.mean_force;
  const double density_ratio = g.runs.front().mixture_density / w.runs.front().mixture_density;
  const double se = ratio * std::hypot(g.pooled.force_standard_error / g.pooled.profile.mean_force,
                                       w.pooled.force_standard_error / w.pooled.profile.mean_force);
  INFO("F " << w.pooled.profile.mean_force << " -> " << g.pooled.profile.mean_force << " N, ratio " << ratio << " +- "
            << se << ", mixture density ratio " << density_ratio);
  CHECK(ratio > 1.0);
  CHECK(ratio == Approx(density_ratio).margin(4 * 0.026));
}

// The industrial jet (p = 380 MPa, v0 ≈ 855 m/s, MODEL.md §7 extreme variant) on the reference
// column at h = 2 mm: no bead ever gets through the target plane (no tunnelling at the default
// step), no NaN, every step converged, and the force is the momentum flux. The column is the
// reference one because a 1.5 mm plug passes in 2 µs, about the time the footprint takes to form
// (3.5 R/v0 = 1.6 µs at 855 m/s): its window fell on the tail (balance 0.39 for seed 1). Over
// seeds 1–10 one run's balance is 0.94–1.06 (SD 0.037), so the bounds are 0.85 and 1.15 (4 SD).
TEST_CASE("the industrial jet at 855 m/s stays on the right side of the target", "[jet][stability]") {
  jet::jet_parameters p;
  p.pressure = 380e6;
  p.standoff = 2e-3;
  const double plane = -p.standoff;
  double lowest = 1;
  bool finite = true;
  double first_step_speed = -1;  // the fastest bead after the first flight step
  const auto watch = [&](const world<jet::jet_config>& w, const step_report&) {
    if (first_step_speed < 0)
      for (std::size_t i = 0; i < w.body_count(); ++i)
        first_step_speed = std::max(first_step_speed, double(w.bodies().velocity[i].norm()));
    for (std::size_t i = 0; i < w.body_count(); ++i) {
      lowest = std::min(lowest, w.bodies().position[i].z() - w.bodies().shape[i].radius - plane);
      finite = finite && math::all_finite(w.bodies().position[i]);
    }
  };
  const auto run = jet::run_jet(p, jet::no_progress{}, watch);
  // Bernoulli with C_vel = 0.98: 0.98 √(2 · 380 MPa / 1000 kg/m³) = 854.34 m/s, carried by the
  // beads themselves (one step of drag takes a few 1e-6 of it).
  CHECK(first_step_speed == Approx(854.34).epsilon(1e-4));
  CHECK(finite);
  CHECK(lowest > -1e-3 * p.bead_diameter_min);
  CHECK(run.flight.unconverged_steps == 0);
  const auto r = jet::analyze(run);
  INFO("F " << r.profile.mean_force << " N, balance " << r.momentum_balance);
  CHECK(r.momentum_balance > 0.85);
  CHECK(r.momentum_balance < 1.15);
}
