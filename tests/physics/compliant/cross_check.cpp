// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "../nscd/pile_support.hpp"

using namespace moreau;

namespace {
struct hertz_pile : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
};
}  // namespace

// The same 500-bead pile, settled with NSCD (Signorini–Coulomb + Moreau–Jean) and then relaxed
// with Hertz–Mindlin + velocity Verlet (E = 1e9 Pa, e = 0.1 to damp the relaxation, Δt = 0.2 T_Rayleigh): the two
// models agree on the floor reaction (= weight) and on the packing fraction within 2 %.
TEST_CASE("Hertz-Mindlin and NSCD agree on a settled pile", "[compliant][cross_check]") {
  const test::pile_geometry geometry{};
  world<defaults<double>> nscd{{.contact_law = {.friction = 0.4},
                                .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500}}};
  const auto floor = test::build_pile(nscd, 500, geometry);
  for (int k = 0; k < 400; ++k) nscd.step(5e-4);
  double nscd_reaction = 0;
  for (int k = 0; k < 10; ++k) {
    nscd.step(5e-4);
    nscd_reaction += nscd.wall_reaction(floor).z() / 10;
  }

  world<hertz_pile> dem{{.contact_law = {.young_modulus = 1e9, .poisson_ratio = 0.3, .friction = 0.4, .restitution = 0.1}}};
  const auto dem_floor = test::build_pile(dem, 500, geometry);
  for (std::size_t i = 0; i < nscd.body_count(); ++i) dem.bodies().position[i] = nscd.bodies().position[i];
  dem.bodies_changed();
  dem.step(1e-12);
  const double dt = 0.2 * dem.last_report().critical_time_step;
  for (int k = 0; k < 3000; ++k) dem.step(dt);
  double dem_reaction = 0;
  // The floor reaction of the relaxed pile rings: averaged over 500 steps (0.5 ms) it read
  // −0.3 % of the weight in the release build and +2.7 % in the native one (FMA, another path);
  // over 5 ms, +0.57 % and +0.42 % (2026-12-25).
  for (int k = 0; k < 5000; ++k) {
    dem.step(dt);
    dem_reaction += dem.wall_reaction(dem_floor).z() / 5000;
  }

  const double weight = test::total_mass(nscd) * test::g;
  const double phi_nscd = test::bottom_packing_fraction(nscd, geometry.tube_radius);
  const double phi_dem = test::bottom_packing_fraction(dem, geometry.tube_radius);
  INFO("weight " << weight << " NSCD " << nscd_reaction << " DEM " << dem_reaction << " phi " << phi_nscd << " / "
                 << phi_dem << " dt " << dt << " max overlap " << dem.last_report().max_interpenetration);
  CHECK(nscd_reaction == Approx(weight).epsilon(2e-3));
  CHECK(dem_reaction == Approx(weight).epsilon(0.02));
  CHECK(phi_dem == Approx(phi_nscd).epsilon(0.02));
  CHECK(phi_nscd > 0.5);
}
