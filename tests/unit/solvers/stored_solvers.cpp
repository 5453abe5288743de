// SPDX-License-Identifier: MIT
// The solvers on a stored W, ADMM on the De Saxcé form (solvers/admm.hpp) and semi-smooth Newton
// on the Alart–Curnier function (solvers/semismooth_newton.hpp), against exact solutions: one
// contact sticking and sliding, a two-contact stack with a mass ratio of 1e3, a frictionless LCP
// built from a known complementary pair, and agreement with block NLGS on a well-conditioned
// frictional problem; then the automatic policy on the stored problem.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <Eigen/Dense>

#include <moreau/core/cone.hpp>
#include <moreau/core/random.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/automatic.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/semismooth_newton.hpp>

using namespace moreau;
using solvers::admm;

namespace {

solvers::local_problem admm_problem(const Eigen::MatrixXd& w, const Eigen::VectorXd& q, const Eigen::VectorXd& mu) {
  solvers::local_problem p;
  p.delassus = solvers::block_sparse_matrix::from_sparse(w.sparseView());
  p.free_velocity = q;
  p.friction = mu;
  return p;
}

template <class Solver = admm> typename Solver::parameters tight() {
  typename Solver::parameters p;
  p.tolerance = 1e-12;
  return p;
}

template <class Solver> constexpr solver_family family_of() {
  return std::is_same_v<Solver, admm> ? solver_family::admm : solver_family::newton;
}

// Two bodies stacked on the ground, masses m1 (bottom) and m2 (top), no rotation: contact 1
// ground–body 1, contact 2 body 1–body 2, normals up. u1 = v1, u2 = v2 − v1, so per direction
//   W = [[1/m1, −1/m1], [−1/m1, 1/m1 + 1/m2]]   (the same for n, t, s: no coupling).
solvers::local_problem two_body_stack(double m1, double m2, double g_dt, double mu) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(6, 6);
  for (int i = 0; i < 3; ++i) {
    w(i, i) = 1 / m1;
    w(i, 3 + i) = w(3 + i, i) = -1 / m1;
    w(3 + i, 3 + i) = 1 / m1 + 1 / m2;
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = -g_dt;  // both fall at g Δt: only the ground contact closes freely
  return admm_problem(w, q, Eigen::Vector2d(mu, mu));
}

}  // namespace

TEMPLATE_TEST_CASE("stored solvers: one sticking contact gets r = -W^-1 q", "[admm]", admm, solvers::semismooth_newton) {
  Eigen::Matrix3d w;
  w << 2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0;
  const Eigen::Vector3d exact(1.0, -0.2, 0.1);  // inside K_0.5: |r_T| = 0.224 < 0.5
  const Eigen::Vector3d q = -w * exact;        // u = W r + q = 0
  TestType solver;
  Eigen::VectorXd r;
  const auto report = solver.solve(admm_problem(w, q, Eigen::VectorXd::Constant(1, 0.5)), r, tight<TestType>());
  REQUIRE(report.converged);
  CHECK(report.finished_by == family_of<TestType>());
  CHECK((r - exact).norm() < 1e-9);
}

TEMPLATE_TEST_CASE("stored solvers: one sliding contact slides at the cone edge against the slip", "[admm]", admm, solvers::semismooth_newton) {
  // W = I decouples: r_n = 1 closes u_n; the sticking r_T = (−2, 0) lies outside K_0.5, so
  // r_T = −μ r_n q_T/|q_T| = (−0.5, 0) and u_T = q_T + r_T = (1.5, 0), opposite to r_T.
  const Eigen::Vector3d q(-1.0, 2.0, 0.0);
  TestType solver;
  Eigen::VectorXd r;
  const auto report = solver.solve(admm_problem(Eigen::Matrix3d::Identity(), q, Eigen::VectorXd::Constant(1, 0.5)), r,
                                   tight<TestType>());
  REQUIRE(report.converged);
  CHECK((r - Eigen::Vector3d(1.0, -0.5, 0.0)).norm() < 1e-9);
}

TEMPLATE_TEST_CASE("stored solvers: a two-body stack with a mass ratio of 1e3 carries both weights", "[admm]", admm, solvers::semismooth_newton) {
  // At rest both u vanish: r2 = m2 g Δt, r1 = (m1 + m2) g Δt, no friction needed.
  for (const auto& [m1, m2] : {std::pair{1e-3, 1.0}, std::pair{1.0, 1e-3}}) {
    const double g_dt = 9.81e-4;
    TestType solver;
    Eigen::VectorXd r;
    const auto report = solver.solve(two_body_stack(m1, m2, g_dt, 0.3), r, tight<TestType>());
    REQUIRE(report.converged);
    CHECK(r[0] == Approx((m1 + m2) * g_dt).epsilon(1e-9));
    CHECK(r[3] == Approx(m2 * g_dt).epsilon(1e-9));
    CHECK(std::abs(r[1]) + std::abs(r[2]) + std::abs(r[4]) + std::abs(r[5]) < 1e-12 * r[0]);
  }
}

TEMPLATE_TEST_CASE("stored solvers: a frictionless LCP returns its known complementary solution", "[admm]", admm, solvers::semismooth_newton) {
  // r* with every third contact open (u* > 0 there), q = u* − W r*, μ = 0: the solution is
  // unique because W is positive definite.
  split_mix64 rng(11);
  const int n = 20;
  Eigen::MatrixXd a(3 * n, 3 * n);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = rng.uniform() - 0.5;
  const Eigen::MatrixXd w = a * a.transpose() / double(3 * n) + 0.05 * Eigen::MatrixXd::Identity(3 * n, 3 * n);
  Eigen::VectorXd exact = Eigen::VectorXd::Zero(3 * n), u = Eigen::VectorXd::Zero(3 * n);
  for (int k = 0; k < n; ++k) {
    if (k % 3 == 0) u[3 * k] = 0.5 + rng.uniform();
    else exact[3 * k] = 0.5 + rng.uniform();
    u[3 * k + 1] = rng.uniform() - 0.5;  // μ = 0: the tangential velocity is free
    u[3 * k + 2] = rng.uniform() - 0.5;
  }
  const Eigen::VectorXd q = u - w * exact;
  TestType solver;
  Eigen::VectorXd r;
  const auto report = solver.solve(admm_problem(w, q, Eigen::VectorXd::Zero(n)), r, tight<TestType>());
  REQUIRE(report.converged);
  CHECK((r - exact).lpNorm<Eigen::Infinity>() < 1e-9);
}

TEMPLATE_TEST_CASE("stored solvers: agrees with block NLGS on a diagonally dominant frictional problem", "[admm]", admm, solvers::semismooth_newton) {
  // Blocks coupled at 5 % of the diagonal and μ = 0.3: NLGS converges fast and the solution is
  // unique, so both solvers must find the same r.
  split_mix64 rng(4);
  const int n = 30;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int k = 0; k < n; ++k) {
    w.block<3, 3>(3 * k, 3 * k) = Eigen::Matrix3d::Identity() * (1.0 + rng.uniform());
    if (k + 1 < n) {
      Eigen::Matrix3d c;
      for (int i = 0; i < 9; ++i) c.data()[i] = 0.05 * (rng.uniform() - 0.5);
      w.block<3, 3>(3 * k, 3 * k + 3) = c;
      w.block<3, 3>(3 * k + 3, 3 * k) = c.transpose();
    }
  }
  Eigen::VectorXd q(3 * n);
  for (int i = 0; i < 3 * n; ++i) q[i] = rng.uniform() - (i % 3 == 0 ? 0.8 : 0.5);
  const auto p = admm_problem(w, q, Eigen::VectorXd::Constant(n, 0.3));
  TestType solver;
  Eigen::VectorXd r_admm, r_nlgs;
  REQUIRE(solver.solve(p, r_admm, tight<TestType>()).converged);
  solvers::block_gauss_seidel<> nlgs;
  REQUIRE(nlgs.solve(p, r_nlgs, {.tolerance = 1e-13, .sweeps_per_check = 1, .max_checks = 10000}).converged);
  CHECK((r_admm - r_nlgs).lpNorm<Eigen::Infinity>() < 1e-9 * r_nlgs.lpNorm<Eigen::Infinity>());
}

TEMPLATE_TEST_CASE("stored solvers: a solved warm start is a fixed point: zero iterations", "[admm]", admm, solvers::semismooth_newton) {
  const auto p = two_body_stack(1.0, 1e-3, 9.81e-4, 0.3);
  TestType solver;
  Eigen::VectorXd r;
  REQUIRE(solver.solve(p, r, tight<TestType>()).converged);
  const auto again = solver.solve(p, r, tight<TestType>());
  CHECK(again.converged);
  CHECK(again.iterations == 0);
}

TEST_CASE("admm and newton: bad parameters are refused with the value named", "[admm]") {
  const auto p = two_body_stack(1.0, 1.0, 1e-3, 0.3);
  admm solver;
  Eigen::VectorXd r;
  admm::parameters bad;
  bad.tolerance = -1;
  CHECK_THROWS_WITH(solver.solve(p, r, bad), Catch::Contains("ADMM tolerance") && Catch::Contains("-1"));
  bad = {};
  bad.residual_ratio = 0.5;
  CHECK_THROWS_WITH(solver.solve(p, r, bad), Catch::Contains("residual_ratio") && Catch::Contains("0.5"));
  Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(5);
  CHECK_THROWS_WITH(solver.solve(p, wrong_size, {}), Catch::Contains("3 entries per contact"));
  solvers::semismooth_newton newton;
  solvers::semismooth_newton::parameters bad_newton;
  bad_newton.armijo = 0.7;
  CHECK_THROWS_WITH(newton.solve(p, r, bad_newton), Catch::Contains("armijo") && Catch::Contains("0.7"));
  CHECK_THROWS_WITH(newton.solve(p, wrong_size, {}), Catch::Contains("3 entries per contact"));
}

namespace {
solve_report automatic_to_1e_10(const solvers::local_problem& problem, Eigen::VectorXd& r) {
  solvers::stored_automatic<> solver;
  solvers::stored_automatic<>::parameters prm;
  prm.tolerance = 1e-10;
  prm.sweeps_per_check = 1;
  prm.max_checks = 100000;
  return solver.solve(problem, r, prm);
}
}  // namespace

TEST_CASE("stored_automatic: NLGS alone on an easy problem, a hand-over where NLGS stalls", "[admm]") {
  // Easy: the two-body stack of equal masses converges in a few sweeps, before any window ends.
  {
    Eigen::VectorXd r;
    const auto report = automatic_to_1e_10(two_body_stack(1.0, 1.0, 1e-3, 0.3), r);
    CHECK(report.converged);
    CHECK(report.finished_by == solver_family::gauss_seidel);
    CHECK(report.admm_iterations == 0);
  }
  // Hard: a light body under a heavy one (m2/m1 = 1e3): Gauss–Seidel's contraction per sweep is
  // m2/(m1 + m2) ≈ 0.999, so 1e-10 would take ~2e4 sweeps; the hand-over finishes it (Newton:
  // the active set, both contacts closed and sticking, is right from NLGS's iterate).
  {
    Eigen::VectorXd r;
    const auto report = automatic_to_1e_10(two_body_stack(1e-3, 1.0, 9.81e-4, 0.3), r);
    CHECK(report.converged);
    CHECK(report.finished_by == solver_family::newton);
    CHECK(report.newton_iterations > 0);
    CHECK(report.iterations < 2000);
    CHECK(r[3] == Approx(9.81e-4).epsilon(1e-8));
  }
}
