// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/jet.hpp>

using namespace moreau;

// A small jet with polyhedral garnet (30 beads, Cv = 20 %, h = 3 mm): the grains are in the
// sample, eq. M makes the bodies' masses add up to ρ_mix V, and since every bead stops on the target the
// impulse the target receives is the sample's momentum M v0, less the few per mille that air
// drag takes over h (v(h) = v0 exp(−h/λ̄)), and beads caught in the canon. A sample this small
// scatters, measured over seeds 1–12 with both deposit searches (before and after 2026-12-23):
// the deposit of the grains' bounding spheres (up to half the canon radius) finds no place for
// 0–5 of the 30, hence at least 25 placed; the abrasive fraction comes out 0.13–0.20 for 0.2
// (8–16 grains), hence 0.1–0.26; and 2 of the 15 samples run to the end reached the settling
// budget still moving (seed 7 before, seed 1 after), so one run's `settled` is not asserted (the
// impulse check holds either way).
TEST_CASE("polyhedral jet: grains in the sample, target impulse = sample momentum", "[jet][polyhedra]") {
  jet::jet_parameters p;
  p.bead_count = 30;
  p.abrasive_volume_ratio = 0.2;
  p.standoff = 3e-3;
  double sample_mass = 0;  // Σ m_i of the bodies in flight, read off the world at the first step
  const auto first_step = [&](const auto& w, const step_report&) {
    if (sample_mass > 0) return;
    for (std::size_t i = 0; i < w.body_count(); ++i) sample_mass += 1 / double(w.bodies().inverse_mass[i]);
  };
  const auto run = jet::run_jet<jet::polyhedral_jet_config>(p, jet::no_progress{}, first_step);
  const auto& s = run.sample;
  REQUIRE(s.beads + s.dropped == 30);
  REQUIRE(s.beads >= 25);
  CHECK(s.phases.abrasive_count >= 3);
  CHECK(s.phases.achieved_volume_ratio >= 0.1);
  CHECK(s.phases.achieved_volume_ratio <= 0.26);
  // Eq. M: the water beads' density makes the bodies' masses add up to ρ_mix V, ρ_mix the
  // mixture of the Cv achieved (and not ρ_wb V nor the garnet counted twice).
  const double mass = (s.phases.achieved_volume_ratio * 4100 + (1 - s.phases.achieved_volume_ratio) * 1000) * s.volume;
  CHECK(sample_mass == Approx(mass).epsilon(1e-9));
  double impulse = 0;
  const auto& sensor = *run.sensor;
  for (std::size_t k = 0; k < sensor.step_count(); ++k) impulse += sensor.forces()[k] * run.time_step;
  const double expected = mass * run.exit_velocity * std::exp(-p.standoff / s.mean_drag_length);
  CHECK(impulse / expected == Approx(1.0).margin(0.03));
  CHECK(run.flight.unconverged_steps == 0);
  CHECK(run.flight.max_interpenetration < 0.05);
  CHECK(run.flight.energy_end < run.flight.energy_start);
}
