// SPDX-License-Identifier: MIT
// The policy of a step whose solver stops at its iteration cap (world_definition::unconverged):
// continue with the last iterate (reported), or stop with an error naming the step.
#include <catch2/catch.hpp>

#include <moreau/moreau.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
// A column of 5 spheres on a floor, solved with one sweep and one check to an unreachable tolerance.
template <class World> void column(World& w) {
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  for (int k = 0; k < 5; ++k) w.add_body(shapes::sphere<double>{1e-3}, {.position = {0, 0, 1e-3 + 2e-3 * k}, .material = m});
}
world_definition<defaults<double>> capped(on_unconverged policy) {
  world_definition<defaults<double>> d;
  d.solver.tolerance = 1e-300;
  d.solver.sweeps_per_check = 1;
  d.solver.max_checks = 1;
  d.unconverged = policy;
  return d;
}
}  // namespace

TEST_CASE("a step whose solver hits its cap continues by default and says so", "[scene][solver]") {
  world<defaults<double>> w{capped(on_unconverged::continue_with_last_iterate)};
  column(w);
  for (int k = 0; k < 3; ++k) w.step(1e-4);
  CHECK_FALSE(w.last_report().solver.converged);
  CHECK(w.last_report().solver.iterations == 1);
  CHECK(w.step_count() == 3);
}

TEST_CASE("with on_unconverged::stop the step that hits the cap throws, naming it", "[scene][solver][bad_input]") {
  world<defaults<double>> again{capped(on_unconverged::stop)};
  column(again);
  bool threw = false;
  for (int k = 0; k < 200 && !threw; ++k) {
    try {
      again.step(1e-4);
    } catch (const moreau::error& e) {
      threw = true;
      CHECK_THAT(e.what(), Contains("stopped at its cap (1 sweeps)") && Contains("at step " + std::to_string(again.step_count())));
    }
  }
  CHECK(threw);
  CHECK_FALSE(again.last_report().solver.converged);
}
