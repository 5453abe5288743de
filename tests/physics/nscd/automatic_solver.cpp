// SPDX-License-Identifier: MIT
// The world's automatic solver (solvers/automatic.hpp): NLGS until it stalls, then semi-smooth
// Newton and ADMM on the step's W, assembled through the step's own kernels
// (contact/step_assembly.hpp).
#include <catch2/catch.hpp>

#include <algorithm>

#include <moreau/contact/step_assembly.hpp>
#include <moreau/solvers/automatic.hpp>

#include "pile_support.hpp"

using namespace moreau;

namespace {

// NLGS that also keeps the stored problem of its step, assembled after the solve: then q must
// be the world's own q (world::local_problem()) and W its W. The world owns its solver, so the
// problem is kept here.
solvers::local_problem last_stored;

struct assembling_nlgs {
  using gauss_seidel = solvers::nonlinear_gauss_seidel<>;
  using parameters = gauss_seidel::parameters;
  using order = gauss_seidel::order;
  static void validate(const parameters& p, std::string_view where) { gauss_seidel::validate(p, where); }
  template <class Problem> solve_report solve(const Problem& problem, const parameters& params) {
    const solve_report report = gauss_seidel{}.solve(problem, params);
    using T = typename Problem::scalar;
    contact::step_assembly_workspace<T> workspace;
    last_stored = contact::step_local_problem(problem, workspace);
    return report;
  }
};

struct spheres_assembling : defaults<double> {
  using solver = assembling_nlgs;
};
struct polyhedra_assembling : defaults<double> {
  using shapes = shape_set<moreau::shapes::convex_polyhedron<double>, moreau::shapes::sphere<double>>;
  using solver = assembling_nlgs;
};
struct spheres_automatic : defaults<double> {
  using solver = solvers::automatic<>;
};
struct spheres_nlgs : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<>;
};

template <class World> void same_problem(const World& w, const solvers::local_problem& stored) {
  const solvers::local_problem exported = w.local_problem();
  REQUIRE(stored.contact_count() == exported.contact_count());
  REQUIRE(stored.contact_count() > 20);
  const Eigen::MatrixXd a = Eigen::MatrixXd(stored.delassus.to_sparse());
  const Eigen::MatrixXd b = Eigen::MatrixXd(exported.delassus.to_sparse());
  // Two constructions (unit impulses through the step's kernels; H M⁻¹ Hᵀ from the contact
  // operators): equal to round-off.
  CHECK((a - b).lpNorm<Eigen::Infinity>() <= 1e-12 * b.lpNorm<Eigen::Infinity>());
  CHECK((stored.free_velocity - exported.free_velocity).lpNorm<Eigen::Infinity>() <=
        1e-9 * exported.free_velocity.lpNorm<Eigen::Infinity>());
  CHECK(stored.friction == exported.friction);
}

// 12 spheres on a floor, densities 10 and 10 000 alternating: a mass ratio of 1e3 between
// neighbours (benchmarks/fclib_problems, Moreau_MassRatioStack).
template <class World> void mass_ratio_stack(World& w) {
  const auto light = w.add_material({.density = 10}), heavy = w.add_material({.density = 10000});
  w.add(boundaries::plane<double>{}, light);
  for (int k = 0; k < 12; ++k)
    w.add_body(shapes::sphere<double>{1e-3},
               {.position = {1e-5 * (k % 3), 0, 1e-3 + 2e-3 * k}, .material = k % 2 == 0 ? light : heavy});
}

}  // namespace

TEST_CASE("step_local_problem: a sphere pile's W and q equal world::local_problem's", "[automatic]") {
  world<spheres_assembling> w{{.contact_law = {.friction = 0.4}}};
  test::build_pile(w, 120);
  for (int k = 0; k < 150; ++k) w.step(1e-4);
  same_problem(w, last_stored);
}

TEST_CASE("step_local_problem: polyhedra and spheres, general W_aa, equal world::local_problem's", "[automatic]") {
  world<polyhedra_assembling> w{{.contact_law = {.friction = 0.5}}};
  const auto rock = w.add_material({.density = 3000});
  w.add(boundaries::plane<double>{}, rock);
  split_mix64 rng(3);
  for (int k = 0; k < 24; ++k) {
    const vec3<double> x{3e-3 * (k % 3 - 1), 3e-3 * ((k / 3) % 2), 1.2e-3 + 2.6e-3 * (k / 6)};
    if (k % 4 == 0)
      w.add_body(shapes::sphere<double>{1e-3}, {.position = x, .material = rock});
    else
      w.add_body(shapes::random_grain<double>({.equivalent_diameter = 2e-3}, rng()), {.position = x, .material = rock});
  }
  for (int k = 0; k < 300; ++k) w.step(1e-4);
  same_problem(w, last_stored);
}

TEST_CASE("automatic: on a sphere pile it is NLGS, bit for bit", "[automatic]") {
  // The pile converges within its first window at every step: no hand-over, and the windows cut
  // NLGS's sequence of sweeps and checks without changing it.
  world<spheres_nlgs> nlgs{{.contact_law = {.friction = 0.4}}};
  world<spheres_automatic> automatic{{.contact_law = {.friction = 0.4}}};
  test::build_pile(nlgs, 150);
  test::build_pile(automatic, 150);
  int handed_over = 0, sweeps = 0;
  for (int k = 0; k < 300; ++k) {
    nlgs.step(1e-4);
    automatic.step(1e-4);
    handed_over += automatic.last_report().solver.finished_by != solver_family::gauss_seidel;
    handed_over += automatic.last_report().solver.admm_iterations > 0;
    sweeps += automatic.last_report().solver.iterations;
    REQUIRE(automatic.last_report().solver.iterations == nlgs.last_report().solver.iterations);
  }
  CHECK(handed_over == 0);
  CHECK(sweeps > 300);  // the pile does make NLGS work (it settles)
  double apart = 0;  // the largest distance between a body's two positions [m]
  for (std::size_t i = 0; i < nlgs.body_count(); ++i) {
    apart = std::max(apart, double((automatic.bodies().position[i] - nlgs.bodies().position[i]).norm()));
#ifndef __FMA__
    REQUIRE(automatic.bodies().velocity[i] == nlgs.bodies().velocity[i]);
#endif
  }
  INFO("positions apart by up to " << apart << " m");
#ifndef __FMA__
  CHECK(apart == 0.0);
#else
  // With FMA the compiler fuses multiply-adds in each inlined copy of the sweep as it sees fit,
  // so the same sweeps (equal counts, checked above) round differently in the two call paths:
  // the states agree to rounding only (native preset, 2026-12-25: 1.5e-15 m after 300 steps;
  // one sweep more or less would move them by far more).
  CHECK(apart < 1e-12);
#endif
}

TEST_CASE("automatic: the mass-ratio stack hands over and every step converges", "[automatic]") {
  // Same caps for both (10 000 sweeps a step, QM/16 1e-4), 200 steps of the column settling.
  // NLGS stops at its cap on 3 of them (measured); the automatic solver converges on all.
  const solvers::nonlinear_gauss_seidel<>::parameters caps{.tolerance = 1e-4, .sweeps_per_check = 10,
                                                           .max_checks = 1000};
  world<spheres_nlgs> nlgs{{.contact_law = {.friction = 0.3}, .solver = caps}};
  const solvers::automatic<>::parameters automatic_caps{.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 1000};
  world<spheres_automatic> automatic{{.contact_law = {.friction = 0.3}, .solver = automatic_caps}};
  mass_ratio_stack(nlgs);
  mass_ratio_stack(automatic);
  int nlgs_unconverged = 0, automatic_unconverged = 0, handed_over = 0;
  for (int k = 0; k < 200; ++k) {
    nlgs.step(1e-4);
    automatic.step(1e-4);
    nlgs_unconverged += !nlgs.last_report().solver.converged;
    automatic_unconverged += !automatic.last_report().solver.converged;
    handed_over += automatic.last_report().solver.finished_by != solver_family::gauss_seidel;
  }
  CHECK(nlgs_unconverged >= 1);
  CHECK(automatic_unconverged == 0);
  // Newton or ADMM may finish a handed-over step (finished_by), so any hand-over counts.
  CHECK(handed_over >= 1);
}

TEST_CASE("automatic: bad hand-over settings are refused with the value named", "[automatic]") {
  solvers::automatic<>::parameters bad;
  bad.stall.window_sweeps = 0;
  CHECK_THROWS_WITH(world<spheres_automatic>({.solver = bad}),
                    Catch::Contains("stall window_sweeps must be >= 1") && Catch::Contains("got 0"));
  bad = {};
  bad.fallback.tolerance = 0;
  CHECK_THROWS_WITH(world<spheres_automatic>({.solver = bad}),
                    Catch::Contains("fallback tolerance must be finite and > 0") && Catch::Contains("got 0"));
  bad = {};
  bad.fallback.admm_settings.power_step = 2;
  CHECK_THROWS_WITH(world<spheres_automatic>({.solver = bad}), Catch::Contains("ADMM power_step") && Catch::Contains("2"));
}
