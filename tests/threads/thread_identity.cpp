// SPDX-License-Identifier: MIT
// The step on several threads (OpenMP build, solvers::order::coloured) gives the same numbers
// as on one, bit for bit: a settling bed of 3 000 beads (more than parallel_minimum contacts, so
// every phase runs on the threads and the checks sum over several chunks) stepped from the same
// start on 1, 2 and 3 threads, with the Verlet list (its pairs filtered in chunks) and without.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <moreau/contact/detection/verlet_list.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/io/state_hash.hpp>

#include <moreau/particles/generation/deposit.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>

#include "../physics/nscd/support.hpp"
#include "../unit/solvers/point_mass_problem.hpp"

using namespace moreau;

namespace {
struct coloured_verlet_config : test::coloured_config {
  using broad_phase = contact::verlet_list<>;
};
}  // namespace

TEMPLATE_TEST_CASE("a coloured step gives the same state on 1, 2 and 3 threads", "[threads]", test::coloured_config,
                   coloured_verlet_config) {
  REQUIRE(has_openmp);
  // A geometric deposit (at rest sphere by sphere, not as a whole): freed, it settles.
  split_mix64 rng(4);
  std::vector<double> radii(3000);
  for (double& r : radii) r = 1e-3 * (0.8 + 0.4 * rng.uniform());
  const double R = 0.017;
  const auto deposit = generation::deposit_in_cylinder(radii, {.cylinder_radius = R, .seed = 4});
  std::uint64_t hash[3] = {};
  std::uint64_t sweeps[3] = {};
  int team[3] = {};  // the largest team that swept, as the solver saw it
  std::size_t contacts = 0;
  for (int threads = 1; threads <= 3; ++threads) {
    set_threads(threads);
    world<TestType> w{{.contact_law = {.friction = 0.4},
                       .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 50}}};
    const auto m = w.add_material({.density = 2500});
    w.add(boundaries::plane<double>{}, m);
    w.add(boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 0.2}, m);
    for (std::size_t i = 0; i < radii.size(); ++i)
      if (!std::isnan(deposit.centres[i].x())) w.add_body({radii[i]}, {.position = deposit.centres[i], .material = m});
    for (int k = 0; k < 60; ++k) {
      const step_report r = w.step(1e-4);
      sweeps[threads - 1] += r.solver.iterations;
      team[threads - 1] = std::max(team[threads - 1], r.solver.threads);
    }
    hash[threads - 1] = io::state_hash(w);
    contacts = w.last_report().contacts;
  }
  set_threads(available_threads());
  INFO("contacts " << contacts << " sweeps " << sweeps[0]);
  CHECK(contacts > parallel_minimum);  // above it every phase runs on the threads
  CHECK(sweeps[0] > 60 * 5);  // the bed moves: the solves take many sweeps
  CHECK(sweeps[1] == sweeps[0]);
  CHECK(sweeps[2] == sweeps[0]);
  CHECK(hash[1] == hash[0]);
  CHECK(hash[2] == hash[0]);
  CHECK(team[0] == 1);  // the same bits from runs that all stayed on one thread would prove nothing
  CHECK(team[1] == 2);
  CHECK(team[2] == 3);
}

// The stored problem's coloured block NLGS (solvers/block_gauss_seidel.hpp) on 1, 2 and 3 threads:
// 40 000 contacts on 60 000 point masses, so each colour holds more than parallel_minimum
// contacts and runs on the threads; 30 sweeps from r = 0 give the same reactions bit for bit.
TEST_CASE("coloured block NLGS gives the same reactions on 1, 2 and 3 threads", "[threads]") {
  REQUIRE(has_openmp);
  const contact::local_problem p = test::make_point_mass_problem(60000, 40000, 0.0, 5).problem;
  solvers::order::delassus_colouring colouring;
  colouring(p.delassus.block_count, p.delassus.row_start, p.delassus.column);
  std::size_t largest = 0;
  for (std::size_t c = 0; c < colouring.colour_count(); ++c)
    largest = std::max<std::size_t>(largest, colouring.group_start()[c + 1] - colouring.group_start()[c]);
  INFO("colours " << colouring.colour_count() << ", largest " << largest);
  CHECK(largest > parallel_minimum);
  solvers::block_gauss_seidel<solvers::criteria::natural_map, solvers::order::coloured> solver;
  decltype(solver)::parameters params;
  params.tolerance = 1e-300;  // never met: exactly max_checks × sweeps_per_check sweeps
  params.sweeps_per_check = 10;
  params.max_checks = 3;
  Eigen::VectorXd r[3];
  for (int threads = 1; threads <= 3; ++threads) {
    set_threads(threads);
    const solve_report report = solver.solve(p, r[threads - 1], params);
    CHECK(report.iterations == 30);
    CHECK(report.threads == threads);  // the colours ran on that many threads
  }
  set_threads(available_threads());
  CHECK(solvers::natural_map_error(p, r[0]) < 0.5 * solvers::natural_map_error(p, Eigen::VectorXd::Zero(p.free_velocity.size())));
  CHECK(r[1] == r[0]);
  CHECK(r[2] == r[0]);
}
