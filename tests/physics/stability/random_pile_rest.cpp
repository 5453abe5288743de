// SPDX-License-Identifier: MIT
// A random settled pile left alone for 1e5 steps (50 s), beside the crystal pyramid of
// long_run.cpp: 60 polydisperse spheres (r 0.6-1.2 mm, mu = 0.4) in an 8 mm tube, settled until
// their kinetic energy is below 1e-12 |E| (or 40 000 steps), then stepped on. Whether such a pile
// comes to rest depends on the seed and on the rounding: spheres have no rolling resistance, and a
// bead in a pocket that is not quite a minimum keeps rolling. Measured over solver seeds 1-8
// (2026-12-25, the energy tracked every step), solved to 1e-6: 7 of 8 settle in the release
// build, 4 of 8 in the native one (FMA), and the largest creep is 8.8e-9 m (release) but 3.5e-4 m
// (native, a bead that rolled away); solved to 1e-4, 5 of 8 settle in both. What holds in both
// builds, and tells the two tolerances apart:
// - the energy is never gained: at 1e-6 the largest gain at any step was 2.3e-8 |E| (release)
//   and 1.4e-8 |E| (native); at 1e-4, 7.9e-7 and 1.2e-6 |E|. The bound is 5e-8 |E|.
// - the median creep of the 8 piles: at 1e-6, 1.3e-9 m (release) and 2.1e-8 m (native); at
//   1e-4, 9.6e-7 and 2.4e-7 m. The bound is 1e-7 m.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../nscd/pile_support.hpp"

using namespace moreau;

TEST_CASE("a random settled pile solved to 1e-6 gains no energy in 1e5 steps and its median creep is bounded", "[stability][long_rest]") {
  std::vector<double> creeps;
  int settled = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                               .solver = {.tolerance = 1e-6, .sweeps_per_check = 10, .max_checks = 500, .seed = seed}}};
    test::build_pile(w, 60, {.tube_radius = 0.004});
    const double scale = std::abs(w.potential_energy());
    int settle = 0;
    for (; settle < 1200 || (settle < 40000 && w.kinetic_energy() > 1e-12 * scale); ++settle) w.step(2.5e-4);
    settled += w.kinetic_energy() <= 1e-12 * scale;
    const auto x0 = w.bodies().position;
    const double e0 = w.kinetic_energy() + w.potential_energy();
    double max_gain = 0;
    for (int k = 0; k < 100000; ++k) {
      w.step(5e-4);
      max_gain = std::max(max_gain, w.kinetic_energy() + w.potential_energy() - e0);  // every step: no transient unseen
    }
    double creep = 0;
    for (std::size_t i = 0; i < w.body_count(); ++i) creep = std::max(creep, (w.bodies().position[i] - x0[i]).norm());
    creeps.push_back(creep);
    INFO("seed " << seed << ", " << settle << " settling steps, creep " << creep << " m, energy gain "
                 << max_gain / std::abs(e0) << " |E|");
    CHECK(max_gain <= 5e-8 * std::abs(e0));
  }
  std::sort(creeps.begin(), creeps.end());
  const double median = 0.5 * (creeps[3] + creeps[4]);
  INFO(settled << " of 8 settled; median creep " << median << " m, largest " << creeps.back() << " m");
  CHECK(median < 1e-7);
}
