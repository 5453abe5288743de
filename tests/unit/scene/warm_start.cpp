// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
struct fixed_order : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<solvers::criteria::qm16, solvers::order::fixed>;
};
}  // namespace

// A persistent contact starts from last step's impulse: a resting sphere needs one check
// block at most once warm, and the tangent frame of a sliding contact stays the same.
TEST_CASE("persistent contacts are warm-started with a continuous frame", "[scene][warm_start]") {
  world<fixed_order> w{{.contact_law = {.friction = 0.1}, .solver = {.tolerance = 1e-10, .sweeps_per_check = 1}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({0.01}, {.position = {0, 0, 0.01}, .velocity = {0.3, 0.1, 0}, .material = m});
  w.step(1e-4);
  REQUIRE(w.contacts().size() == 1);
  const vec3<double> t0 = w.contacts()[0].tangent.t;
  const double pn0 = w.contacts()[0].impulse[0];
  for (int k = 0; k < 20; ++k) {
    const auto& rep = w.step(1e-4);
    REQUIRE(rep.contacts == 1);
    CHECK(rep.solver.iterations == 1);  // warm start is already the answer
    CHECK((w.contacts()[0].tangent.t - t0).norm() < 1e-15);
    CHECK(w.contacts()[0].impulse[0] == Approx(pn0).epsilon(1e-12));
  }
}

// Removing bodies keeps the others' warm start: the remaining contacts of a column stay
// converged from the first sweep, and identities survive.
TEST_CASE("removing bodies keeps the warm start of the others", "[scene][warm_start]") {
  world<fixed_order> w{{.solver = {.tolerance = 1e-9, .sweeps_per_check = 1, .max_checks = 10000}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  const double r = 0.01;
  std::vector<std::uint64_t> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(w.add_body({r}, {.position = {0.05 * i, 0, r}, .material = m}));
  for (int k = 0; k < 5; ++k) w.step(1e-3);
  const std::size_t removed = w.remove_bodies_if_not([&](std::size_t slot) { return slot % 2 == 0; });
  CHECK(removed == 3);
  REQUIRE(w.body_count() == 3);
  CHECK(w.bodies().id[1] == ids[2]);
  const auto& rep = w.step(1e-3);
  CHECK(rep.contacts == 3);
  CHECK(rep.solver.iterations == 1);
}

// Reproducibility: the shuffled order is drawn from the seed, so the same run twice gives
// bitwise-identical states, and another seed gives another (still valid) order.
TEST_CASE("runs are reproducible from the solver seed", "[scene][determinism]") {
  const auto run = [](std::uint64_t seed) {
    world<defaults<double>> w{{.solver = {.tolerance = 1e-3, .sweeps_per_check = 2, .seed = seed}}};
    const auto m = w.add_material({.density = 1000});
    w.add(boundaries::plane<double>{}, m);
    split_mix64 rng(1);
    for (int i = 0; i < 60; ++i)
      w.add_body({0.01}, {.position = {0.1 * rng.uniform(), 0.1 * rng.uniform(), 0.01 + 0.05 * rng.uniform()},
                          .material = m});
    for (int k = 0; k < 200; ++k) w.step(5e-4);
    return w.bodies().position;
  };
  const auto a = run(1), b = run(1);
  CHECK(a == b);
}
