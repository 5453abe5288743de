// SPDX-License-Identifier: MIT
// Erosion from a jet run (jet/impact_recorder.hpp, jet/erosion.hpp): a bead hitting the target is
// one impact with the velocity it came in with, and removes its model's closed-form volume; over a
// run the rate follows the model's velocity exponent. (The kerf's identity u ∫ d(y) dy = Σ ė_i A_i
// is tested in tests/unit/post/.)
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include <moreau/contact/laws/frictionless.hpp>
#include <moreau/jet.hpp>

using namespace moreau;

namespace {
struct falling_bead : defaults<double> {
  using contact_law = contact::frictionless;
  using kinematics = translation_only;
};
}  // namespace

// A garnet bead at (0.1, −0.2) mm moving at (3, 0, −40) m/s onto the plane z = −h, no gravity:
// one impact, at its position, with v_n = 40 and v_t = 3 m/s exactly (the velocity before the
// contact step), however long it rests there; a bead of another material is not recorded.
TEST_CASE("impact recorder: one impact per arrival, with the incoming velocity", "[jet][erosion]") {
  constexpr double h = 2e-3, r = 90e-6;
  world<falling_bead> w{{.gravity = {0, 0, 0}}};
  const auto garnet = w.add_material({.density = 4100}), water = w.add_material({.density = 1000});
  const auto target = w.add(boundaries::plane<double>{.point = {0, 0, -h}, .normal = {0, 0, 1}}, garnet);
  w.add_body({r}, {.position = {0.1e-3, -0.2e-3, -h + 5 * r}, .velocity = {3, 0, -40}, .material = garnet});
  w.add_body({r}, {.position = {-0.5e-3, 0, -h + 5 * r}, .velocity = {0, 0, -40}, .material = water});
  jet::impact_recorder recorder(target, h, garnet);
  for (int k = 0; k < 4000; ++k) {
    w.step(1e-8);
    recorder(w);
  }
  REQUIRE(recorder.impacts().size() == 1);
  const jet::target_impact& i = recorder.impacts().front();
  CHECK(i.normal_speed == 40.0);
  CHECK(i.tangential_speed == 3.0);
  CHECK(i.mass == Approx(4100 * 4.0 / 3.0 * math::pi<double> * r * r * r).epsilon(1e-12));
  CHECK(i.x == Approx(0.1e-3 + 3 * i.time).epsilon(1e-9));  // where it landed: it slid at 3 m/s until then
  CHECK(i.y == Approx(-0.2e-3).epsilon(1e-12));
  CHECK(i.time == Approx(4 * r / 40).margin(2e-8));  // the gap of 4 r at 40 m/s, to a step
}

// One garnet bead (r = 90 µm, m = 1.25199e-8 kg) at V = 50 m/s, 15° from the plane, through the
// recorder and the Finnie model (K = 2, ψ = 2, p = 1.05 GPa, c = 0.5): tan 15° ≤ K/6, so
// ΔV = c m V²/(p ψ K) (sin 30° − 3 sin² 15°) = 1.11426e-15 m³ (computed by hand from the 1960 form).
TEST_CASE("jet erosion: one bead's impact removes Finnie's closed-form volume", "[jet][erosion]") {
  constexpr double h = 2e-3, r = 90e-6, speed = 50, angle = 15 * math::pi<double> / 180;
  world<falling_bead> w{{.gravity = {0, 0, 0}}};
  const auto garnet = w.add_material({.density = 4100});
  const auto target = w.add(boundaries::plane<double>{.point = {0, 0, -h}, .normal = {0, 0, 1}}, garnet);
  w.add_body({r}, {.position = {0, 0, -h + 3 * r},
                   .velocity = {speed * std::cos(angle), 0, -speed * std::sin(angle)},
                   .material = garnet});
  jet::impact_recorder recorder(target, h, garnet);
  for (int k = 0; k < 2000; ++k) {
    w.step(1e-8);
    recorder(w);
  }
  REQUIRE(recorder.impacts().size() == 1);
  const jet::target_impact& i = recorder.impacts().front();
  CHECK(i.mass == Approx(1.2519875e-8).epsilon(1e-7));
  CHECK(jet::impact_volume(jet::erosion_model::finnie, i, 4100) == Approx(1.1142618e-15).epsilon(1e-6));
}

// The erosion rate of a run against the model's velocity exponent. Without gravity the flight
// would be the same at any speed, only faster: quadratic drag (dv/dt = −v|v|/λ) traces the same
// paths, the rigid contacts scale their impulses with v, Δt = 0.02 r_min/v0 and the sinks' stop
// time scale with 1/v0. At 2 v0 each bead would hit where and at the angle it did, twice as fast
// and twice as soon, so the Finnie volume of an impact (∝ m V²) is 4 times larger and the rate of
// a ring (impacts per second) 8 times; the brittle model's (∝ v_n^(19/6)) volume 2^(19/6) = 8.98
// and rate 2^(25/6) = 17.96 times. Gravity (1e-9 m over the flight) is amplified by the dense
// collisions of the pile on the target, so a seed's impacts differ between the two speeds and the
// ratios hold for the ensemble only. Measured on four disjoint 20-seed ensembles (seeds 1–80,
// 2026-12-25): speed ratio 2.03 ± 0.08 (standard deviation over the ensembles), Finnie volume
// 3.84 ± 0.19, rate 7.65 ± 0.53, brittle volume 8.39 ± 0.65, rate 17.0 ± 1.3, impact count
// 0.93 ± 0.08; the bounds are 4 of those deviations around the model's ratios. A model or a recorder
// that took another speed or exponent (V³: volume ×8, V: ×2; brittle v_n²: ×4) falls outside.
TEST_CASE("jet erosion: the rate follows the model's velocity exponent over a run", "[jet][erosion]") {
  jet::jet_parameters p;
  p.column_height = 1e-3;
  p.standoff = 3e-3;
  p.abrasive_volume_ratio = 0.2;
  p.exit_velocity = 150;
  jet::jet_parameters fast = p;
  fast.exit_velocity = 300;
  fast.stop_time = p.stop_time / 2;  // the sinks' one time constant, scaled with the rest
  jet::point_options o{.seeds = 20, .jobs = 2};
  const auto total_rate = [](const jet::erosion_result& e) {
    double sum = 0;
    for (std::size_t i = 0; i < e.rates.rate.size(); ++i) sum += e.rates.rate[i] * e.rates.area[i];
    return sum;
  };
  const auto ratios = [&](jet::erosion_model model) {
    o.erosion = {.model = model, .exposure_time = 1.0};
    const auto slow = jet::run_point<jet::jet_config>(p, o);
    const auto quick = jet::run_point<jet::jet_config>(fast, o);
    REQUIRE(slow.erosion.has_value());
    REQUIRE(quick.erosion.has_value());
    const auto& a = *slow.erosion;
    const auto& b = *quick.erosion;
    INFO("impacts " << a.impacts << " -> " << b.impacts << ", mean speed " << a.mean_impact_speed << " -> "
                    << b.mean_impact_speed << " m/s, angle " << a.mean_impact_angle_deg << " -> "
                    << b.mean_impact_angle_deg << " deg, volume " << a.removed_volume << " -> " << b.removed_volume
                    << ", rate " << total_rate(a) << " -> " << total_rate(b));
    REQUIRE(a.impacts >= 50);
    CHECK(double(b.impacts) / double(a.impacts) == Approx(1.0).margin(4 * 0.08));
    CHECK(b.mean_impact_speed / a.mean_impact_speed == Approx(2.0).margin(4 * 0.08));
    return std::pair{b.removed_volume / a.removed_volume, total_rate(b) / total_rate(a)};
  };
  const auto [finnie_volume, finnie_rate] = ratios(jet::erosion_model::finnie);
  CHECK(finnie_volume == Approx(4.0).margin(4 * 0.19));
  CHECK(finnie_rate == Approx(8.0).margin(4 * 0.53));
  const auto [brittle_volume, brittle_rate] = ratios(jet::erosion_model::brittle);
  CHECK(brittle_volume == Approx(std::pow(2.0, 19.0 / 6.0)).margin(4 * 0.65));
  CHECK(brittle_rate == Approx(std::pow(2.0, 25.0 / 6.0)).margin(4 * 1.3));
}

// The result line, the files, and the refusals of the erosion analysis.
TEST_CASE("jet erosion: result fields, files and bad options", "[jet][erosion]") {
  jet::jet_parameters p;
  p.column_height = 1e-3;
  p.standoff = 3e-3;
  p.abrasive_volume_ratio = 0.2;
  jet::point_options o{.seeds = 1, .jobs = 1};
  o.erosion = {.model = jet::erosion_model::finnie, .traverse_speed = 5e-3, .exposure_time = 1.0, .kerf_samples = 401};
  const auto r = jet::run_point<jet::jet_config>(p, o);
  REQUIRE(r.erosion.has_value());
  const auto& e = *r.erosion;
  CHECK(e.mean_impact_speed < r.runs.front().exit_velocity * 1.01);
  CHECK(jet::result_line(r).find("erosion_max_depth_um=") != std::string::npos);
  std::ostringstream csv, kerf;
  jet::write_erosion_csv(csv, e);
  jet::write_kerf_csv(kerf, e);
  CHECK(csv.str().rfind("r_mid_mm,rate_um_per_s,depth_um\n", 0) == 0);
  o.erosion.exposure_time = -1;
  CHECK_THROWS_WITH(jet::run_point<jet::jet_config>(p, o), Catch::Matchers::Contains("erosion exposure_time"));
}
