// SPDX-License-Identifier: MIT
// Golden values: the state hash (io/state_hash.hpp) after a fixed run of each world the engine
// offers, and the hash of the default AWJ run, committed so that a refactoring that should not
// change any number is checked bit for bit. A change that is meant to move results updates
// these values in the same commit and says why.
//
// The values hold for the Release build on x86-64 without FMA (the `release` preset, SSE2
// rounding). The `native` preset fuses multiply-adds, so its numbers differ in the last bits:
// tests/CMakeLists.txt finds that out at configure time and registers golden.not_applicable,
// disabled, instead of this binary; the sanitize preset leaves these runs out too.
#ifdef __FMA__
#error "golden values hold for builds without fused multiply-adds; tests/CMakeLists.txt leaves this file out of FMA builds"
#endif
#include <catch2/catch.hpp>

#include <cinttypes>
#include <cstdio>
#include <vector>

#include <moreau/io/state_hash.hpp>
#include <moreau/jet/abrasive_jet.hpp>
#include <moreau/particles/generation/deposit.hpp>
#include <moreau/moreau.hpp>

namespace {
using namespace moreau;

struct hertz_verlet : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
};
struct frictionless_point_masses : defaults<double> {
  using kinematics = translation_only;
  using contact_law = contact::frictionless;
};
struct mixed_shapes : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
};

// `count` spheres of radius r(0.8 + 0.4 u) deposited in a cylinder on a floor (the geometric
// deposit: each at its lowest stable spot), then `steps` free steps of dt under gravity. The
// beds' values moved on 2026-12-23 with the deposit's search by radius classes (other centres).
template <class World> std::uint64_t run_bed(World& w, std::size_t count, int steps, double dt, bool sort = true) {
  constexpr double r = 1e-3;
  const auto m = w.add_material({.density = 2500});
  split_mix64 rng(7);
  std::vector<double> radii(count);
  for (double& x : radii) x = r * (0.8 + 0.4 * rng.uniform());
  const double R = std::sqrt(double(count) / (0.6 * 16)) * 1.1 * r + 2 * r;  // a layer about 8 diameters deep
  const auto deposit = generation::deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = 7});
  w.add(boundaries::plane<double>{}, m);
  w.add(boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 100 * r}, m);
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isnan(deposit.centres[i].x()))
      w.add_body(shapes::sphere<double>{radii[i]}, {.position = deposit.centres[i], .material = m});
  if constexpr (requires { w.sort_bodies_spatially(); })
    if (sort) w.sort_bodies_spatially();
  for (int k = 0; k < steps; ++k) w.step(dt);
  return io::state_hash(w);
}

void report(const char* name, std::uint64_t h) {
  std::printf("golden %s = 0x%016" PRIx64 "\n", name, h);
}
}  // namespace

TEST_CASE("golden state: sphere beds of 1e3 and 1e4 bodies (defaults)", "[golden]") {
  world<defaults<double>> small;
  const std::uint64_t h3 = run_bed(small, 1000, 200, 1e-4);
  report("spheres_1e3", h3);
  CHECK(h3 == 0xc357bffa1febfc77ull);
  world<defaults<double>> large;
  const std::uint64_t h4 = run_bed(large, 10000, 20, 1e-4);
  report("spheres_1e4", h4);
  CHECK(h4 == 0x8b4a084eededcf98ull);
}

TEST_CASE("golden state: frictionless point masses, Hertz-Mindlin with velocity Verlet, mixed shapes", "[golden]") {
  world<frictionless_point_masses> point_masses;
  const std::uint64_t hf = run_bed(point_masses, 1000, 200, 1e-4);
  report("frictionless_1e3", hf);
  CHECK(hf == 0x65c1e60a5851b782ull);

  world<hertz_verlet> dem{{.contact_law = {.young_modulus = 1e8, .poisson_ratio = 0.3, .friction = 0.4,
                                           .restitution = 0.3}}};
  const std::uint64_t hh = run_bed(dem, 500, 400, 2e-6);
  report("hertz_verlet_500", hh);
  CHECK(hh == 0x75d963b94b64f9e9ull);

  // Spheres and polyhedra: grains dropped into a box of spheres.
  world<mixed_shapes> mixed;
  const auto m = mixed.add_material({.density = 2500});
  mixed.add(boundaries::plane<double>{}, m);
  split_mix64 rng(3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const vec3<double> x{2.6e-3 * i, 2.6e-3 * j, 1.2e-3 + 2.6e-3 * k};
        const body_state<double> s{.position = x, .material = m};
        if ((i + j + k) % 2 == 0)
          mixed.add_body(shapes::random_grain<double>({.equivalent_diameter = 2e-3}, rng()), s);
        else
          mixed.add_body(shapes::sphere<double>{1e-3}, s);
      }
  for (int k = 0; k < 300; ++k) mixed.step(1e-4);
  const std::uint64_t hm = io::state_hash(mixed);
  report("mixed_64", hm);
  CHECK(hm == 0x29e541fc810f90f0ull);
}

TEST_CASE("golden state: the default AWJ run (h = 10 mm, Cv = 0, 4 mm column, seed 1)", "[golden][jet]") {
  const jet::jet_run run = jet::run_jet(jet::jet_parameters{});
  const jet::jet_result r = jet::analyze(run);
  io::fnv1a h;
  for (const double t : run.sensor->times()) h.add(t);
  for (const double f : run.sensor->forces()) h.add(f);
  for (std::size_t s = 0; s < run.sensor->step_count(); ++s)
    for (std::size_t i = 0; i < run.sensor->rings().ring_count(); ++i) h.add(run.sensor->ring_impulse(s, i));
  h.add(run.sample.height);
  h.add(run.sample.phases.water_bead_density);
  h.add(r.profile.mean_force);
  h.add(r.fit.gaussian_radius);
  h.add(r.fit.peak_pressure);
  std::printf("golden awj_default: F = %.17g N, rG = %.17g m, Pmax = %.17g Pa, steps %zu, sweeps %" PRIu64 "\n",
              r.profile.mean_force, r.fit.gaussian_radius, r.fit.peak_pressure, run.sensor->step_count(),
              std::uint64_t(run.flight.iterations));
  report("awj_default", h.value());
  // 2026-12-22: the jet's Verlet list orders each step's contacts by (i, j) instead of the grid's
  // walk; the 10-seed ensemble moved within 1.4 standard errors (benchmarks/README.md, AWJ demo).
  // 2026-12-23: the deposit's search by radius classes places the sample's beads differently;
  // the 10-seed ensemble moved within 0.5 standard errors (benchmarks/README.md, deposit).
  CHECK(h.value() == 0x57207161491dff78ull);
}
