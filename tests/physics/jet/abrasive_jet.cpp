// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include <moreau/jet.hpp>

using namespace moreau;

// Eq. M: with the corrected water-bead density the sample's mean density is exactly
// Cv ρ_ab + (1 − Cv) ρ_w, and the abrasive subset keeps the parent granulometry (KS test).
TEST_CASE("phase assignment: mixture density exact, abrasive granulometry = parent", "[jet][phases]") {
  const auto d = jet::sample_diameters(jet::uniform_by_number{0.12e-3, 0.24e-3}, 4000, 5);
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

// The whole model on a short column (≈ 2.5 mm, ~190 beads) at h = 2 mm: the mean force on the
// target is of the order of the momentum flux ρ_mix S v0 v(h) (MODEL.md §8.2 check 5), the
// footprint is fitted by a Gaussian with rG of the order of the canon radius, and every step
// converged. One seed of so short a column scatters widely: over seeds 1–12 the balance spread
// 0.91–1.19 and the fit correlation 76.7–99.7 %, so the former bounds (10 %, > 90 %) failed for
// 6 of the 12 seeds and held for seed 1 by luck (0.97, 93.9 %). The bounds are now 25 % and
// > 60 %, outside that spread; the 5 % balance is checked on the mean of six seeds of the
// reference scene below (release run only: this test is the one the sanitizers run).
TEST_CASE("the AWJ model on a short column: momentum balance and a Gaussian footprint", "[jet][physics]") {
  jet::jet_parameters p;
  p.column_height = 2.5e-3;
  p.standoff = 2e-3;
  p.sweeps_per_check = 10;
  const auto run = jet::run_jet(p);
  const auto r = jet::analyze(run);
  INFO("beads " << run.sample.beads << " F " << r.profile.mean_force << " balance " << r.momentum_balance << " rG "
                << r.fit.gaussian_radius << " corr " << r.fit.correlation_percent);
  CHECK(run.sample.beads > 150);
  CHECK(run.sample.packing_fraction >= 0.50);
  CHECK(run.sample.packing_fraction <= 0.64);
  CHECK(r.momentum_balance == Approx(1.0).epsilon(0.25));
  CHECK(r.fit.correlation_percent > 60.0);
  CHECK(r.fit.gaussian_radius > 0.5 * p.canon_diameter / 2);
  CHECK(r.fit.gaussian_radius < 3.0 * p.canon_diameter / 2);
  CHECK(r.fit.peak_pressure == Approx(r.profile.mean_force / (math::pi<double> * std::pow(r.fit.gaussian_radius, 2))));
  CHECK(run.flight.unconverged_steps == 0);
  CHECK(run.flight.max_interpenetration < 1e-3);
  // Eq. 5 and its mass-conservation variant differ by exp(−h/λ̄) exactly.
  CHECK(r.force_eq5 / r.force_mass_conservation == Approx(std::exp(-p.standoff / run.sample.mean_drag_length)));
}

// h = 0: the target closes the tube. With the canon ending 5 mean diameters above the target
// the beads escape sideways and the force stays at the momentum flux (a one-bead slit clogged:
// F fell below 5 N within 10 µs); the plateau search starts after the first-step spike of the
// whole column. The target field VTK series has one file per written step plus the window.
TEST_CASE("the AWJ model at h = 0 does not clog, and the target field VTK series lines up", "[jet][physics]") {
  jet::jet_parameters p;
  p.column_height = 2.5e-3;
  p.standoff = 0;
  // One sample at h = 0 scatters widely (the study: 42.4 ± 7.1 N over 3 seeds), so the balance
  // is asserted on the mean of three. A clogged mouth lets F fall below 5 N in 10 µs (a balance
  // near 0.1), and that is what the bounds catch: over seeds 1–12 one run's balance spread
  // 0.53–1.12 (mean 0.90), and the means of the four triples 0.84–0.99, so the former ±15 %
  // around 1 failed for one triple of four.
  jet::jet_run run;
  jet::jet_result r;
  double balance = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    p.seed = seed;
    run = jet::run_jet(p);
    r = jet::analyze(run);
    const double transit = 0.18e-3 / run.exit_velocity;
    const double first_impact = run.sensor->times().front();  // the target is touched at once
    INFO("seed " << seed << " F " << r.profile.mean_force << " balance " << r.momentum_balance << " window "
                 << r.profile.window_begin << " .. " << r.profile.window_end << " first " << first_impact);
    CHECK(r.profile.window_begin >= first_impact + 0.9 * transit);
    CHECK(r.profile.window_end - r.profile.window_begin > 4 * transit);
    CHECK(run.flight.unconverged_steps == 0);
    balance += r.momentum_balance / 3;
  }
  CHECK(balance > 0.6);
  CHECK(balance < 1.4);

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

// The reference scene itself (MODEL.md §7, h = 10 mm, Cv = 0), over an ensemble of 6 seeds:
// the mean plateau force equals the momentum flux ρ S v0 v(h) within 5 % (MODEL.md §8.2 item 5),
// and it matches eq. 5 within 5 %. One seed is not enough for a 5 % test: seeds 1–6 give
// F = 42.3–47.1 N (eq. 5: 45.1 N, spread 4.6 %) and balances 0.926–1.033, so seed 1 alone
// passed at 4.5 % and a change of rounding alone (another order of the candidate pairs) moved
// it to 5.2 %. The mean of 6 has a spread of about 1.9 %, under half the tolerance: over two
// such samples of 6 (both orders) the means were −0.4 % and +1.5 % off eq. 5, balances 0.984
// and 1.003. About 6 × 7 s in Release; left out of the sanitizer run (CMakePresets.json).
TEST_CASE("default AWJ scene, 6 seeds: mean momentum balance and force within 5 percent", "[jet][physics]") {
  const std::array<std::uint64_t, 6> seeds{1, 2, 3, 4, 5, 6};
  const auto e = jet::run_ensemble(jet::jet_parameters{}, seeds);
  double balance = 0, force_over_eq5 = 0, lowest_correlation = 100;
  for (const auto& r : e.runs) {
    balance += r.momentum_balance / double(e.runs.size());
    force_over_eq5 += r.profile.mean_force / r.force_eq5 / double(e.runs.size());
    lowest_correlation = std::min(lowest_correlation, r.fit.correlation_percent);
  }
  INFO("F " << e.force.mean << " +- " << e.force.standard_deviation << " N, mean F / eq. 5 " << force_over_eq5
            << ", mean balance " << balance << ", mean correlation " << e.correlation_percent.mean
            << " %, lowest " << lowest_correlation << " %");
  CHECK(balance == Approx(1.0).epsilon(0.05));
  CHECK(force_over_eq5 == Approx(1.0).epsilon(0.05));
  // The fit of one seed varies too: 96.3–99.9 % over these seeds, 94.7 % for one of them built
  // with fused multiply-adds. The mean is steadier (98.7 %, 98.9 % in the two orders).
  CHECK(e.correlation_percent.mean > 97.0);
  CHECK(lowest_correlation > 90.0);
}

// The industrial jet (p = 380 MPa, v0 ≈ 855 m/s, MODEL.md §7 extreme variant) on a short
// column: no bead ever gets through the target plane (no tunnelling at the default step),
// no NaN, every step converged, and the force is of the order of the momentum flux.
TEST_CASE("the industrial jet at 855 m/s stays on the right side of the target", "[jet][stability]") {
  jet::jet_parameters p;
  p.pressure = 380e6;
  p.column_height = 1.5e-3;
  p.standoff = 2e-3;
  p.sweeps_per_check = 10;
  const double plane = -p.standoff;
  double lowest = 1;
  bool finite = true;
  const auto watch = [&](const world<jet::jet_config>& w, const step_report&) {
    for (std::size_t i = 0; i < w.body_count(); ++i) {
      lowest = std::min(lowest, w.bodies().position[i].z() - w.bodies().shape[i].radius - plane);
      finite = finite && math::all_finite(w.bodies().position[i]);
    }
  };
  const auto run = jet::run_jet(p, jet::no_progress{}, watch);
  CHECK(run.exit_velocity == Approx(0.98 * std::sqrt(2 * 380e6 / 1000.0)));
  CHECK(finite);
  CHECK(lowest > -1e-3 * p.bead_diameter_min);
  CHECK(run.flight.unconverged_steps == 0);
  const auto r = jet::analyze(run);
  // "Of the order of": on this short column the balance of one seed spreads widely, 0.56–0.87
  // over seeds 1–10 (mean 0.75; the same under another order of the candidate pairs), so the
  // bounds are 0.5 and 1.5, which a lost or a doubled impulse still breaks.
  CHECK(r.momentum_balance > 0.5);
  CHECK(r.momentum_balance < 1.5);
}
