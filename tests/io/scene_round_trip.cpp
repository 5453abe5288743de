// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <filesystem>

#include <moreau/io/fclib.hpp>
#include <moreau/moreau.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>

using namespace moreau;

// A step's problem dumped from a scene to FCLIB and read back is the same problem (W, q, μ to
// the last bit), and solving the read problem with the block NLGS gives the impulses of the
// in-scene matrix-free solve, within the tolerance both were solved to.
TEST_CASE("a scene's step problem survives the FCLIB round trip and solves to the same impulses", "[io][fclib]") {
  world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                             .solver = {.tolerance = 1e-10, .sweeps_per_check = 5, .max_checks = 20000}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  split_mix64 rng(4);
  for (int i = 0; i < 30; ++i)
    w.add_body({0.01}, {.position = {0.04 * rng.uniform(), 0.04 * rng.uniform(), 0.01 + 0.08 * rng.uniform()},
                        .material = m});
  for (int k = 0; k < 300; ++k) w.step(1e-3);
  const solvers::local_problem problem = w.local_problem();
  const Eigen::VectorXd r_scene = w.impulses();
  REQUIRE(problem.contact_count() > 10);

  const auto file = std::filesystem::temp_directory_path() / "moreau_scene_round_trip.hdf5";
  io::write_fclib_local(file, problem);
  const io::fclib_problem back = io::read_fclib(file);
  std::filesystem::remove(file);
  CHECK(back.problem.contact_count() == problem.contact_count());
  CHECK((Eigen::MatrixXd(back.problem.delassus.to_sparse()) - Eigen::MatrixXd(problem.delassus.to_sparse())).norm() == 0.0);
  CHECK((back.problem.free_velocity - problem.free_velocity).norm() == 0.0);
  CHECK((back.problem.friction - problem.friction).norm() == 0.0);

  solvers::block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed> solver;
  Eigen::VectorXd r;
  const auto report = solver.solve(back.problem, r, {.tolerance = 1e-12, .sweeps_per_check = 5, .max_checks = 20000});
  CHECK(report.converged);
  CHECK(solvers::natural_map_error(back.problem, r_scene) < 1e-8);
  // Frictional problems may have several solutions; the velocities u = W r + q are unique.
  const Eigen::VectorXd u_scene = solvers::local_velocity(back.problem, r_scene);
  const Eigen::VectorXd u_file = solvers::local_velocity(back.problem, r);
  CHECK((u_scene - u_file).norm() <= 1e-8 * std::max(1.0, u_scene.norm()));
  CHECK((r_scene - r).norm() <= 1e-4 * r_scene.norm());
}
