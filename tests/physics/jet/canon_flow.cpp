// SPDX-License-Identifier: MIT
// The launch by the stream (jet/launch.hpp, canon_flow_jet_config): every bead leaves the tube
// once, slower than the stream; heavier abrasive leaves slower relative to the water beads; the
// exit record survives packing; checkpoints are refused with it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <moreau/jet.hpp>

using namespace moreau;

namespace {
jet::jet_parameters short_canon_flow() {
  jet::jet_parameters p;
  p.column_height = 1e-3;
  p.standoff = 3e-3;
  p.abrasive_volume_ratio = 0.2;  // enough garnet beads in a short column for a mean
  p.canon_flow.tube_length = 10e-3;
  return p;
}
}  // namespace

// Seeds 1–4 of a 1 mm column through a 10 mm tube (U = v0 = 319 m/s, 1/7 power law): every bead
// crosses the exit once and below the stream's peak, and the point's statistics pool them.
// The abrasive/water ratio of mean exit speeds falls when the garnet density doubles (4 100 →
// 8 200 kg/m³): measured 0.966–0.997 (mean 0.978) against 0.891–0.934 (mean 0.914) over these
// seeds; the seed spread is ±0.02, so the 4-seed means must differ by more than 0.03.
TEST_CASE("canon flow: the beads leave the tube once, and denser abrasive leaves relatively slower", "[jet][canon_flow]") {
  const auto point = [](double abrasive_density) {
    jet::jet_parameters p = short_canon_flow();
    p.abrasive_density = abrasive_density;
    return jet::run_point<jet::canon_flow_jet_config>(p, {.seeds = 4, .jobs = 2});
  };
  const jet::study_point light = point(4100), heavy = point(8200);
  for (const auto* r : {&light, &heavy}) {
    REQUIRE(r->exit.has_value());
    for (const auto& run : r->runs) {
      REQUIRE(run.exit.has_value());
      CHECK(run.exit->beads_not_exited == 0);
      CHECK(run.exit->crossings.size() == run.sample.beads);
      for (const auto& e : run.exit->crossings) {
        CHECK(e.axial_speed > 0);
        CHECK(e.axial_speed < run.exit_velocity * 120.0 / 98.0);
        CHECK(e.radius < run.parameters.canon_diameter / 2);
      }
    }
    CHECK(r->exit->abrasive.beads > 20);
    CHECK(r->exit->water_to_stream > 0.7);
    CHECK(r->exit->water_to_stream < 1.0);
    CHECK(jet::result_line(*r).find("exit_velocity_ratio=") != std::string::npos);
    // The radial distribution against the raw crossings: every crossing in one ring, and the
    // density profile's second moment, Σ density_i A_i/(πR²) (r_in² + r_out²)/2, is the raw
    // abrasive ⟨r²⟩ to within the binning error, at most half the widest ring's r_out² − r_in².
    std::size_t crossings = 0;
    double binned_r2 = 0, inner = 0, widest = 0, raw_r2 = 0;
    const double R = r->runs.front().parameters.canon_diameter / 2;
    for (std::size_t i = 0; i < r->exit->ring_outer_radius.size(); ++i) {
      crossings += r->exit->abrasive_count[i] + r->exit->water_count[i];
      const double outer = r->exit->ring_outer_radius[i];
      const double band = outer * outer - inner * inner;
      binned_r2 += r->exit->abrasive_density[i] * band / (R * R) * (outer * outer + inner * inner) / 2;
      widest = std::max(widest, band);
      inner = outer;
    }
    for (const auto& run : r->runs)
      for (const auto& e : run.exit->crossings)
        if (e.abrasive) raw_r2 += e.radius * e.radius / double(r->exit->abrasive.beads);
    CHECK(crossings == r->exit->abrasive.beads + r->exit->water.beads);
    CHECK(std::abs(binned_r2 - raw_r2) <= widest / 2);
    CHECK(r->exit->abrasive_rms_radius * r->exit->abrasive_rms_radius == Approx(raw_r2).epsilon(1e-12));
  }
  INFO("ratio: light " << light.exit->abrasive_to_water << ", heavy " << heavy.exit->abrasive_to_water);
  CHECK(light.exit->abrasive_to_water - heavy.exit->abrasive_to_water > 0.03);
  // The footprint still forms: the flight lasted past the last exit and the target was loaded.
  CHECK(light.ensemble.pooled.profile.mean_force > 5.0);
}

// A run launched by the stream keeps its exit crossings through pack_run/unpack_run (an MPI
// study sends them to rank 0), and refuses a checkpoint, which would not hold them.
TEST_CASE("canon flow: the exit record travels with the run, and checkpoints are refused", "[jet][canon_flow]") {
  jet::jet_parameters p = short_canon_flow();
  p.column_height = 0.6e-3;
  const jet::jet_run run = jet::run_jet<jet::canon_flow_jet_config>(p);
  REQUIRE(run.exit.has_value());
  const jet::jet_run back = jet::unpack_run(jet::pack_run(run), run.parameters, "test");
  REQUIRE(back.exit.has_value());
  CHECK(back.exit->crossings.size() == run.exit->crossings.size());
  CHECK(back.exit->crossings.back().axial_speed == run.exit->crossings.back().axial_speed);
  CHECK(back.exit->last_exit_time == run.exit->last_exit_time);
  p.checkpoint_file = "moreau_canon_flow.ckpt";
  p.checkpoint_every = 100;
  CHECK_THROWS_WITH(jet::run_jet<jet::canon_flow_jet_config>(p),
                    Catch::Matchers::Contains("run it without checkpoint or restart"));
  p.checkpoint_every = 0;
  p.checkpoint_file.clear();
  p.canon_flow.tube_length = -1;
  CHECK_THROWS_WITH(p.validate(), Catch::Matchers::Contains("canon_flow.tube_length"));
}
