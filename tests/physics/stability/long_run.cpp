// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "../nscd/pile_support.hpp"

using namespace moreau;

namespace {
// Resident set size from /proc/self/statm [bytes] (0 where /proc is absent).
std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * 4096;
}

struct drag_config : defaults<double> {
  using drag = moreau::drag::quadratic;
};

// FNV-1a over the bytes of every position and velocity: a fingerprint of the state.
template <class W> std::uint64_t state_hash(const W& w) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const vec3<double>& v) {
    unsigned char bytes[sizeof(double) * 3];
    std::memcpy(bytes, v.data(), sizeof bytes);
    for (const unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    mix(w.bodies().position[i]);
    mix(w.bodies().velocity[i]);
    mix(w.bodies().angular_velocity[i]);
  }
  return h;
}
}  // namespace

// A pile at rest for 1e5 steps: no creep of the bed, no energy gain, and memory flat (the step
// reuses its arrays: no allocation once warmed up). The pile is a square pyramid of 91 equal
// spheres in a box (6 × 6 on the floor, each sphere above in the hollow of four), at rest from
// the start: every sphere is held, so any motion is the engine's. A settled random pile is
// not a fair scene for these bounds: over solver seeds 1–6, a 60-sphere random pile crept by
// 3.6e-8 to 6.6e-5 m, some beads moving to and fro in their pockets for the whole 50 s (rigid
// spheres have no rolling resistance), and only the seed it was tuned on passed. The pyramid
// crept 3.5e-9 to 7.7e-9 m and never gained energy over seeds 1–4, under two different orders
// of the candidate pairs (benchmarks/README.md).
TEST_CASE("a pile at rest for 1e5 steps: no creep, no energy gain, flat memory", "[stability][long_rest]") {
  world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                             .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 500}}};
  const double r = 1e-3;
  const int base = 6;
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  const double lo = -r, hi = (base - 1) * 2 * r + r;  // side walls touching the bottom layer
  w.add(boundaries::plane<double>{.point = {lo, 0, 0}, .normal = {1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {hi, 0, 0}, .normal = {-1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, lo, 0}, .normal = {0, 1, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, hi, 0}, .normal = {0, -1, 0}}, m);
  for (int layer = 0; layer < base; ++layer)
    for (int i = 0; i < base - layer; ++i)
      for (int j = 0; j < base - layer; ++j)
        w.add_body({r},
                   {.position = {(i + 0.5 * layer) * 2 * r, (j + 0.5 * layer) * 2 * r, r + layer * std::sqrt(2.0) * r},
                    .material = m});
  REQUIRE(w.body_count() == 91);
  const auto z0 = w.bodies().position;
  const double e0 = w.kinetic_energy() + w.potential_energy();
  std::size_t rss0 = 0;
  double max_gain = 0;
  for (int k = 0; k < 100000; ++k) {
    w.step(5e-4);
    if (k == 100) rss0 = resident_bytes();  // after the step's arrays have grown to their size
    if (k % 1000 == 0) max_gain = std::max(max_gain, w.kinetic_energy() + w.potential_energy() - e0);
  }
  const std::size_t rss1 = resident_bytes();
  double creep = 0;
  for (std::size_t i = 0; i < w.body_count(); ++i) creep = std::max(creep, (w.bodies().position[i] - z0[i]).norm());
  INFO("creep " << creep << " m, energy gain " << max_gain << " J, RSS " << rss0 << " -> " << rss1 << " bytes");
  CHECK(creep < 1e-4 * r);  // under 1e-4 of the radius over 50 s of rest (measured 3.5e-9 to 7.7e-9 m)
  CHECK(max_gain <= 1e-9 * std::abs(e0));
  CHECK(rss1 <= rss0 + (1u << 20)); // not 1 MiB more
}

// Determinism: the same scene (shuffled order, friction, drag) run twice gives the same state
// bit for bit. The file is built with -ffp-contract=off (tests/CMakeLists.txt).
TEST_CASE("the same run twice gives a bitwise identical state", "[stability][determinism]") {
  const auto run = [] {
    world<drag_config> w{{.contact_law = {.friction = 0.3},
                          .solver = {.tolerance = 1e-4, .sweeps_per_check = 5, .seed = 42},
                          .drag = {.air_density = 1000.0}}};
    test::build_pile(w, 80, {.tube_radius = 0.005});
    for (int k = 0; k < 400; ++k) w.step(2.5e-4);
    return state_hash(w);
  };
  const std::uint64_t first = run(), second = run();
  CHECK(first == second);
}
