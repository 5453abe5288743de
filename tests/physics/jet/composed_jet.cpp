// SPDX-License-Identifier: MIT
// The jet pipeline over Configs other than the paper's (jet::run_jet<Config>): the momentum the
// target receives is the sample's, M v0 exp(−h/λ̄), whatever law, integrator or drag flies it,
// since every bead stops on the target (e = 0) or leaves sideways after its normal impulse.
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/jet.hpp>
#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
// Hertz–Mindlin with velocity Verlet (the DEM cross-check of examples/custom_jet), E = 70 GPa.
struct hertz_jet : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
  using drag = moreau::drag::quadratic;
  static void configure(world_definition<hertz_jet>& d) { d.contact_law.young_modulus = 7e10; }
};
// Frictionless point masses without drag: the cheapest jet the policies allow.
struct frictionless_jet : defaults<double> {
  using kinematics = translation_only;
  using contact_law = contact::frictionless;
};

template <class Config> double impulse_over_momentum(const jet::jet_run& run) {
  const auto& s = run.sample;
  double impulse = 0;
  for (std::size_t k = 0; k < run.sensor->step_count(); ++k) impulse += run.sensor->forces()[k] * run.time_step;
  const double sample_mass = s.phases.mixture_density * s.volume;
  const double arrival = jet::has_grains<Config> || !Config::drag::enabled
                             ? run.exit_velocity
                             : run.exit_velocity * std::exp(-run.parameters.standoff / s.mean_drag_length);
  return impulse / (sample_mass * arrival);
}
}  // namespace

TEST_CASE("a jet composed with Hertz-Mindlin and velocity Verlet delivers the sample's momentum", "[jet][compose]") {
  jet::jet_parameters p;
  p.column_height = 1.5e-3;
  p.standoff = 3e-3;
  const auto run = jet::run_jet<hertz_jet>(p);
  REQUIRE(run.sample.beads > 100);
  CHECK(run.sample.settled);  // by the Moreau–Jean twin
  // The flight step resolves a contact: dt ≤ Rayleigh time of the smallest bead (~4e-8 s).
  CHECK(run.time_step < 4e-8);
  // Measured 0.995; 3 %: beads caught on the canon wall's edge and the sinks' timing.
  CHECK(impulse_over_momentum<hertz_jet>(run) == Approx(1.0).margin(0.03));
  // Hertz at 70 GPa and 318 m/s: overlaps of ~20 % of the radius (measured 0.19), never a pass-through.
  CHECK(run.flight.max_interpenetration < 0.5);
  CHECK(run.flight.energy_end < run.flight.energy_start);
}

TEST_CASE("a jet composed of frictionless point masses without drag delivers M v0", "[jet][compose]") {
  jet::jet_parameters p;
  p.column_height = 1.5e-3;
  p.standoff = 3e-3;
  const auto run = jet::run_jet<frictionless_jet>(p);
  REQUIRE(run.sample.beads > 100);
  CHECK(impulse_over_momentum<frictionless_jet>(run) == Approx(1.0).margin(0.03));
  CHECK(run.flight.unconverged_steps == 0);
}
