// SPDX-License-Identifier: MIT
// The impact sampler of <moreau/jet/impact_diagnostics.hpp> on beads placed by hand, where every
// figure can be worked out on paper.
#include <moreau/jet/impact_diagnostics.hpp>

#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/jet/abrasive_jet.hpp>

using namespace moreau;

TEST_CASE("impact diagnostics: stagnant zone, axis speed, outflow, core packing and flight radius by hand",
          "[jet][impact_diagnostics]") {
  // Target at z = −10 mm, R = 0.38 mm, v0 = 300 m/s, d̄ = 0.18 mm: height and radius bins of
  // 0.09 mm, core bins of 0.18 mm, distance bins of 10/30 mm. Beads of radius 0.05 mm:
  //  A on the axis 0.05 mm above the target, at rest: the stagnant zone, axis bin 0, core bin 0;
  //  B at r = 0.1 mm, 0.2 mm above, v = (150, 0, −30): axis bin 2 (30/300), outflow bin 1
  //    (150/300), core bin 1;
  //  C, D at r = 0.2 and 0.3 mm, 2.1 mm below the exit, v = (0, 0, −300): flight bin 6,
  //    √(2⟨r²⟩) = √(0.04 + 0.09) mm, outer edge 0.35 mm; off the axis (0.19 mm).
  world<jet::jet_config> w{{.gravity = {0, 0, 0}}};
  const auto water = w.add_material({.density = 1000});
  const double r = 0.05e-3, target = -10e-3;
  w.add_body({r}, {.position = {0, 0, target + 0.05e-3}, .material = water});
  w.add_body({r}, {.position = {0.1e-3, 0, target + 0.2e-3}, .velocity = {150, 0, -30}, .material = water});
  w.add_body({r}, {.position = {0.2e-3, 0, -2.1e-3}, .velocity = {0, 0, -300}, .material = water});
  w.add_body({r}, {.position = {0, -0.3e-3, -2.1e-3}, .velocity = {0, 0, -300}, .material = water});
  jet::impact_diagnostics d({.standoff = 10e-3, .canon_radius = 0.38e-3, .exit_velocity = 300,
                             .mean_diameter = 0.18e-3, .every_n_steps = 1});
  d(w, step_report{});
  REQUIRE(d.samples().size() == 1);
  const jet::impact_summary s = d.summarize(-1, 1);
  CHECK(s.samples == 1);
  CHECK(s.stagnant_count == 1);
  CHECK(s.stagnant_height == Approx(0.1e-3));
  CHECK(s.stagnant_width == Approx(r));
  CHECK(s.axis_speed_ratio[0] == Approx(0.0).margin(1e-15));
  CHECK(std::isnan(s.axis_speed_ratio[1]));
  CHECK(s.axis_speed_ratio[2] == Approx(0.1));
  // Scanning down from the top, the first bin below 0.9 v0 is bin 2: its upper edge, 0.27 mm.
  CHECK(s.deceleration_length == Approx(0.27e-3));
  CHECK(s.outflow_speed_ratio[1] == Approx(0.5));
  CHECK(std::isnan(s.outflow_speed_ratio[0]));  // A lies on the axis: no radial direction
  const double bead = 4.0 / 3.0 * math::pi<double> * r * r * r;
  const double core_bin = math::pi<double> * 0.19e-3 * 0.19e-3 * 0.18e-3;
  CHECK(s.core_packing[0] == Approx(bead / core_bin));
  CHECK(s.core_packing[1] == Approx(bead / core_bin));
  CHECK(s.core_packing[2] == 0);
  CHECK(s.distance[6] == Approx(6.5 * 10e-3 / 30));
  CHECK(s.flight_radius[6] == Approx(std::sqrt(0.13) * 1e-3));
  CHECK(s.flight_radius_max[6] == Approx(0.35e-3));
  CHECK(std::isnan(s.flight_radius[5]));
  // A window without samples averages nothing.
  CHECK(d.summarize(1, 2).samples == 0);
}

TEST_CASE("impact diagnostics and the target sensor refuse bad parameters", "[jet][impact_diagnostics][bad_input]") {
  CHECK_THROWS_WITH(jet::impact_diagnostics({.canon_radius = 0}), Catch::Contains("canon_radius must be finite and > 0"));
  CHECK_THROWS_WITH(jet::impact_diagnostics({.standoff = -1}), Catch::Contains("standoff must be finite and >= 0"));
  CHECK_THROWS_WITH(jet::impact_diagnostics({.every_n_steps = 0}), Catch::Contains("every_n_steps must be > 0"));
  CHECK_THROWS_WITH(jet::target_sensor({}, {0, 0, 0}, {}, -1.0), Catch::Contains("far_radius must be finite and >= 0"));
  jet::jet_parameters p;
  p.target_friction = -0.1;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("target_friction must be finite and >= 0 (got -0.1)"));
}
