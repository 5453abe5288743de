// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <moreau/moreau.hpp>

using namespace moreau;

// The assembled local problem of a step is the one the matrix-free solver solved: its
// natural-map error at the world's impulses equals the solver's own, and W is symmetric with the records' diagonal (w_n, w_t, w_t).
namespace {
// What both tests check of an export: one block per contact, the natural-map error at the
// world's impulses equal to the one the matrix-free solver measured, and a symmetric W.
template <class World> solvers::local_problem export_of_solved_step(const World& w) {
  const auto& rep = w.last_report();
  REQUIRE(rep.contacts > 20);
  solvers::local_problem p = w.local_problem();
  CHECK(p.contact_count() == rep.contacts);
  CHECK(solvers::natural_map_error(p, w.impulses()) ==
        Approx(rep.solver.measures.natural_map_error).epsilon(1e-8).margin(1e-14));
  const Eigen::MatrixXd delassus = Eigen::MatrixXd(p.delassus.to_sparse());
  CHECK((delassus - delassus.transpose()).norm() <= 1e-12 * delassus.norm());
  return p;
}
}  // namespace

TEST_CASE("world::local_problem is the problem the matrix-free NLGS solved", "[scene][fclib]") {
  world<defaults<double>> w{{.contact_law = {.friction = 0.4},
                             .solver = {.tolerance = 1e-6, .sweeps_per_check = 5, .max_checks = 2000}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  split_mix64 rng(9);
  for (int i = 0; i < 40; ++i)
    w.add_body({0.01}, {.position = {0.05 * rng.uniform(), 0.05 * rng.uniform(), 0.01 + 0.1 * rng.uniform()},
                        .velocity = {0.1 * rng.uniform(), 0, 0}, .material = m});
  for (int k = 0; k < 300; ++k) w.step(1e-3);
  const solvers::local_problem p = export_of_solved_step(w);
  for (std::size_t k = 0; k < p.contact_count(); ++k) {
    const Eigen::Matrix3d d = p.delassus.diagonal_block(k);
    CHECK(d(0, 1) == Approx(0).margin(1e-12 * d(0, 0)));
    CHECK(d(0, 0) == Approx(1 / w.contacts()[k].inverse_w_n).epsilon(1e-12));
    CHECK(d(1, 1) == Approx(1 / w.contacts()[k].tangent.inverse_w_t).epsilon(1e-12));
    CHECK(d(2, 2) == Approx(d(1, 1)).epsilon(1e-12));
  }
}

// The same for a world with polyhedra: W has general 3×3 blocks (levers off the normal, full
// inertia), its diagonal blocks are the records' W_αα, and the natural-map error of the
// exported problem at the world's impulses is the one the matrix-free solver measured.
TEST_CASE("world::local_problem with polyhedra is the problem the matrix-free NLGS solved", "[scene][fclib][polyhedra]") {
  struct grains : defaults<double> {
    using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
  };
  world<grains> w{{.contact_law = {.friction = 0.4},
                   .solver = {.tolerance = 1e-6, .sweeps_per_check = 5, .max_checks = 2000}}};
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  split_mix64 rng(4);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const body_state<double> s{.position = {2.2e-3 * i, 2.2e-3 * j, 1.2e-3 + 2.2e-3 * k}, .material = m};
        if ((i + j + k) % 3 == 0)
          w.add_body(moreau::shapes::sphere<double>{0.9e-3}, s);
        else
          w.add_body(moreau::shapes::random_grain<double>({.equivalent_diameter = 2e-3}, rng()), s);
      }
  for (int k = 0; k < 400; ++k) w.step(1e-4);
  const solvers::local_problem p = export_of_solved_step(w);
  const Eigen::MatrixXd W = Eigen::MatrixXd(p.delassus.to_sparse());
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(W).eigenvalues().minCoeff() >= -1e-12 * W.norm());
  int coupled = 0;
  for (std::size_t k = 0; k < p.contact_count(); ++k) {
    const Eigen::Matrix3d d = p.delassus.diagonal_block(k);
    CHECK((d - w.contacts()[k].delassus).norm() <= 1e-12 * d.norm());
    if (std::abs(d(0, 1)) + std::abs(d(0, 2)) > 1e-6 * d(0, 0)) ++coupled;
  }
  CHECK(coupled > 0);  // grains: normal and tangential parts coupled by the levers
}
