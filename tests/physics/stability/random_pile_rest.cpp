// SPDX-License-Identifier: MIT
// A random settled pile at rest for 1e5 steps (50 s), beside the crystal pyramid of
// long_run.cpp: 60 polydisperse spheres (r 0.6-1.2 mm, mu = 0.4) in an 8 mm tube, settled until
// their kinetic energy is below 1e-12 |E|, then left alone. Solved to QM/16 1e-4, such a pile
// does not rest: over solver seeds 1-8 three of them kept a bead rolling in its pocket (KE
// 1e-10 to 5e-9 J for 40 000 steps), the others crept by 3e-8 to 2e-6 m, and the bead that
// moved most went 6.3e-5 m: the solve's residual at 1e-4 keeps beads moving, which the
// inelastic impacts do not damp out. Solved to 1e-6, seven seeds of eight settle below
// 1e-12 |E| in 1 200 to 2 900 steps (seed 6 is at 2e-16 J after 40 000), and over the 1e5
// steps of rest the creep was 3.3e-10 to 8.8e-9 m over seeds 1-8, the energy gain at most
// 8.2e-9 |E| (benchmarks/README.md, "Rest"). The bounds are 11x and 6x those figures: a return
// of the loose-tolerance creep (3e-8 to 3e-4 m) or of an energy leak fails them. Three seeds
// are run: 2 and 7, which crept most at 1e-4, and 1.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "../nscd/pile_support.hpp"

using namespace moreau;

TEST_CASE("a random settled pile rests for 1e5 steps when solved to 1e-6: creep and energy bounded", "[stability][long_rest]") {
  for (const std::uint64_t seed : {1ull, 2ull, 7ull}) {
    world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                               .solver = {.tolerance = 1e-6, .sweeps_per_check = 10, .max_checks = 500, .seed = seed}}};
    test::build_pile(w, 60, {.tube_radius = 0.004});
    const double scale = std::abs(w.potential_energy());
    int settle = 0;
    for (; settle < 1200 || (settle < 40000 && w.kinetic_energy() > 1e-12 * scale); ++settle) w.step(2.5e-4);
    INFO("seed " << seed << ", settled in " << settle << " steps");
    REQUIRE(w.kinetic_energy() <= 1e-12 * scale);
    const auto x0 = w.bodies().position;
    const double e0 = w.kinetic_energy() + w.potential_energy();
    double max_gain = 0;
    for (int k = 0; k < 100000; ++k) {
      w.step(5e-4);
      max_gain = std::max(max_gain, w.kinetic_energy() + w.potential_energy() - e0);  // every step: no transient unseen
    }
    double creep = 0;
    for (std::size_t i = 0; i < w.body_count(); ++i) creep = std::max(creep, (w.bodies().position[i] - x0[i]).norm());
    INFO("creep " << creep << " m, energy gain " << max_gain / std::abs(e0) << " |E|");
    CHECK(creep < 1e-7);                          // measured 3.3e-10 to 8.8e-9 m (seeds 1-8)
    CHECK(max_gain <= 5e-8 * std::abs(e0));       // measured at most 8.2e-9 |E|
  }
}
