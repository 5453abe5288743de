// SPDX-License-Identifier: MIT
// Every rule of jet::jet_parameters::validate() and of jet::assign_phases, one bad value each:
// the error names the field (docs/bad_input.md, the jet rows).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <moreau/jet.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
struct rule {
  const char* message;  // what the error must say
  std::function<void(jet::jet_parameters&)> spoil;
};
}  // namespace

TEST_CASE("each jet parameter rule refuses its bad value and names the field", "[jet][bad_input]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<rule> rules = {
      {"canon_diameter", [](auto& p) { p.canon_diameter = 0; }},
      {"bead_diameter_min", [](auto& p) { p.bead_diameter_min = -1e-4; }},
      {"bead_diameter_max must be > bead_diameter_min", [](auto& p) { p.bead_diameter_max = p.bead_diameter_min; }},
      {"bead_diameter_max must be < canon_diameter", [](auto& p) { p.bead_diameter_max = p.canon_diameter; }},
      {"column_height must be finite and > 0", [nan](auto& p) { p.column_height = nan; }},
      {"abrasive_density", [](auto& p) { p.abrasive_density = 0; }},
      {"water_density", [](auto& p) { p.water_density = -1000; }},
      {"exit_velocity must be finite and >= 0", [](auto& p) { p.exit_velocity = -1; }},
      {"pressure", [](auto& p) { p.pressure = 0; }},
      {"velocity_coefficient", [](auto& p) { p.velocity_coefficient = 1.5; }},
      {"air_density must be finite and >= 0", [](auto& p) { p.air_density = -0.1; }},
      {"drag_coefficient must be finite and >= 0", [nan](auto& p) { p.drag_coefficient = nan; }},
      {"standoff must be finite and >= 0", [](auto& p) { p.standoff = -1e-3; }},
      {"time_step must be finite and >= 0", [](auto& p) { p.time_step = -1e-9; }},
      {"displacement_fraction", [](auto& p) { p.displacement_fraction = 0; }},
      {"settle_time_step", [](auto& p) { p.settle_time_step = 0; }},
      {"settle_max_steps must be > 0", [](auto& p) { p.settle_max_steps = 0; }},
      {"target_friction must be finite and >= 0", [](auto& p) { p.target_friction = -0.2; }},
      {"sink_radius must exceed the canon radius", [](auto& p) { p.sink_radius = p.canon_diameter / 4; }},
      {"end_time must be finite and >= 0", [](auto& p) { p.end_time = -1; }},
      {"ring_width", [](auto& p) { p.rings.ring_width = 0; }},
      {"max_radius must be >= ring_width", [](auto& p) { p.rings.max_radius = p.rings.ring_width / 2; }},
      {"checkpoint_every needs a checkpoint_file", [](auto& p) { p.checkpoint_every = 100; }},
  };
  REQUIRE_NOTHROW(jet::jet_parameters{}.validate());
  for (const auto& r : rules) {
    INFO(r.message);
    jet::jet_parameters p;
    r.spoil(p);
    CHECK_THROWS_WITH(p.validate(), Contains(r.message));
  }
}

TEST_CASE("phase assignment refuses a Cv of 1 or more and beads larger than their sample", "[jet][bad_input]") {
  const std::vector<double> radii(10, 1e-4);
  const double bead_volume = 10 * 4.0 / 3.0 * M_PI * 1e-12;
  jet::phase_parameters p;
  p.abrasive_volume_ratio = 1.0;
  CHECK_THROWS_WITH(jet::assign_phases(radii, 2 * bead_volume, p), Contains("abrasive_volume_ratio must lie in [0, 1)"));
  p.abrasive_volume_ratio = 0.05;
  CHECK_THROWS_WITH(jet::assign_phases(radii, 0.5 * bead_volume, p),
                    Contains("bead volume exceeds the sample volume (packing fraction > 1)"));
  CHECK_THROWS_WITH(jet::assign_phases({}, bead_volume, p), Contains("the sample must hold beads"));
  CHECK_NOTHROW(jet::assign_phases(radii, 2 * bead_volume, p));
}
