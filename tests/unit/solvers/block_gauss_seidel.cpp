// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/random.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

#include "point_mass_problem.hpp"

using namespace moreau;
using solvers::block_gauss_seidel;
using solvers::local_problem;

namespace {

local_problem make_problem(const Eigen::MatrixXd& w, const Eigen::VectorXd& q, const Eigen::VectorXd& mu) {
  local_problem p;
  p.delassus = solvers::block_sparse_matrix::from_sparse(w.sparseView());
  p.free_velocity = q;
  p.friction = mu;
  return p;
}

// A symmetric positive definite 3×3 block with normal–tangent coupling.
Eigen::Matrix3d coupled_block() {
  Eigen::Matrix3d w;
  w << 1.0, 0.2, 0.1,  //
      0.2, 2.0, 0.3,   //
      0.1, 0.3, 1.5;
  return w;
}

// The Coulomb law checked directly, contact by contact: r ∈ K_μ, û = u + μ‖u_T‖e_N ∈ K_μ*
// (‖û_T‖ ≤ û_n/μ), and r·û = 0; `scale` sets the absolute tolerance of each test.
void check_complementarity(const local_problem& p, const Eigen::VectorXd& r, double tol) {
  const Eigen::VectorXd u = solvers::local_velocity(p, r);
  for (std::size_t a = 0; a < p.contact_count(); ++a) {
    const Eigen::Vector3d ra = r.segment<3>(Eigen::Index(3 * a));
    Eigen::Vector3d uhat = u.segment<3>(Eigen::Index(3 * a));
    const double mu = p.friction[Eigen::Index(a)];
    uhat[0] += mu * std::hypot(uhat[1], uhat[2]);
    CHECK(std::hypot(ra[1], ra[2]) <= mu * ra[0] + tol);
    CHECK(mu * std::hypot(uhat[1], uhat[2]) <= uhat[0] + tol);
    CHECK(std::abs(ra.dot(uhat)) <= tol);
  }
}

}  // namespace

// The natural-map error by hand: one frictionless-looking contact at rest, r = 0, q = (−1, 0, 0):
// u = q, F = 0 − Π(0 − u) = −(1, 0, 0), so error = ‖F‖/max(‖q‖, ‖r‖, ‖u‖) = 1; at the exact
// solution r = (1/w_n, 0, 0) it is 0.
TEST_CASE("natural-map error matches its definition", "[solvers][local_problem]") {
  const local_problem p = make_problem(Eigen::Matrix3d::Identity() * 2.0, Eigen::Vector3d(-1, 0, 0),
                                       Eigen::VectorXd::Constant(1, 0.5));
  CHECK(solvers::natural_map_error(p, Eigen::Vector3d::Zero()) == Approx(1.0));
  CHECK(solvers::natural_map_error(p, Eigen::Vector3d(0.5, 0, 0)) == Approx(0.0).margin(1e-15));
  // Below machine epsilon the error is not divided: q = 0, r = 0 gives exactly 0.
  const local_problem z = make_problem(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Constant(1, 0.5));
  CHECK(solvers::natural_map_error(z, Eigen::Vector3d::Zero()) == 0.0);
}

// The block-CSR matrix holds exactly the scalar matrix it was built from, a stored diagonal
// block per row, and multiplies like it.
TEST_CASE("block sparse matrix round-trips a scalar sparse matrix", "[solvers][local_problem]") {
  split_mix64 rng(3);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      if ((i / 3 + j / 3) % 2 == 0 && !(i / 3 == 1 && j / 3 == 1)) w(i, j) = rng.uniform() - 0.5;
  const auto b = solvers::block_sparse_matrix::from_sparse(w.sparseView());
  REQUIRE(b.block_count == 4);
  CHECK(b.row_start.back() == b.blocks.size());
  for (std::size_t a = 0; a < 4; ++a) CHECK(b.column[b.diagonal[a]] == a);
  CHECK(b.diagonal_block(1).isZero());  // absent diagonal block stored as zeros
  CHECK((Eigen::MatrixXd(b.to_sparse()) - w).norm() == 0.0);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(12, -1, 2);
  CHECK((b * x - w * x).norm() < 1e-14);
}

// One contact with coupled W_αα and a known solution. Sticking: q = −W r* with r* inside the
// cone gives r = r*, u = 0. Sliding: r* on the cone, u* = −λ(0, cos θ, sin θ) tangent and opposite
// to r*_T, q = u* − W r*. Take-off: q_n > 0 gives r = 0. Both local methods must find them.
TEST_CASE("single coupled contact: sticking, sliding and take-off", "[solvers][block_gauss_seidel]") {
  const Eigen::Matrix3d w = coupled_block();
  const double mu = 0.4, theta = 0.7, lambda = 0.5, rn = 2.0;
  const Eigen::Vector3d r_stick(1.0, 0.1, -0.2);
  const Eigen::Vector3d r_slide(rn, mu * rn * std::cos(theta), mu * rn * std::sin(theta));
  const Eigen::Vector3d u_slide(0, -lambda * std::cos(theta), -lambda * std::sin(theta));
  struct case_data {
    Eigen::Vector3d q, expected;
  };
  const std::vector<case_data> cases{
      {-w * r_stick, r_stick}, {u_slide - w * r_slide, r_slide}, {Eigen::Vector3d(1.0, 0.3, -2.0), Eigen::Vector3d::Zero()}};
  for (const auto method : {solvers::local_method::alart_curnier_newton, solvers::local_method::projected_fixed_point}) {
    for (const case_data& c : cases) {
      const local_problem p = make_problem(w, c.q, Eigen::VectorXd::Constant(1, mu));
      block_gauss_seidel<> solver;
      block_gauss_seidel<>::parameters params;
      params.tolerance = 1e-13;
      params.sweeps_per_check = 1;
      params.local.method = method;
      Eigen::VectorXd r;
      const solve_report report = solver.solve(p, r, params);
      CHECK(report.converged);
      CHECK(report.iterations == 1);  // one contact: a single exact local solve
      CHECK((r - c.expected).norm() < 1e-12);
      CHECK(solvers::natural_map_error(p, r) < 1e-13);
    }
  }
}

// For W_αα = diag(w_n, w_t, w_t) the general Newton and fixed-point solvers (closed form off)
// reproduce the exact sphere solve of contact::local_solution (MODEL.md §4.3) from any start.
TEST_CASE("diagonal isotropic W: general local solvers agree with the exact sphere solve",
          "[solvers][block_gauss_seidel]") {
  split_mix64 rng(17);
  using record = contact::contact_record<double, 3, true>;
  for (int k = 0; k < 2000; ++k) {
    record c{};
    c.inverse_w_n = 0.5 + rng.uniform();
    c.tangent.inverse_w_t = c.inverse_w_n / 3.5;
    c.tangent.friction = 0.8 * rng.uniform();
    c.bias = 0.2 * rng.uniform();
    c.impulse = {rng.uniform(), 0.2 * (rng.uniform() - 0.5), 0.2 * (rng.uniform() - 0.5)};
    const vec3<double> u{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
    const vec3<double> exact = solvers::local_solution(c, u);
    // b = u + bias e_N − W p_old: the velocity at r = 0 with the other contacts frozen.
    const Eigen::Vector3d wdiag(1 / c.inverse_w_n, 1 / c.tangent.inverse_w_t, 1 / c.tangent.inverse_w_t);
    const Eigen::Matrix3d w = wdiag.asDiagonal();
    const Eigen::Vector3d b = u + Eigen::Vector3d(c.bias, 0, 0) - w * c.impulse;
    const Eigen::Vector3d start(3 * rng.uniform(), rng.uniform() - 0.5, rng.uniform() - 0.5);
    for (const auto method : {solvers::local_method::alart_curnier_newton, solvers::local_method::projected_fixed_point}) {
      solvers::local_solve_settings settings;
      settings.method = method;
      settings.enable_exact_isotropic = false;
      const auto result = solvers::solve_one_contact(w, b, c.tangent.friction, start, settings);
      CHECK(result.converged);
      CHECK((result.reaction - exact).norm() <= 1e-12 * std::max(1.0, exact.norm()));
    }
    solvers::local_solve_settings fast;
    CHECK((solvers::solve_one_contact(w, b, c.tangent.friction, start, fast).reaction - exact).norm() <=
          1e-14 * std::max(1.0, exact.norm()));
  }
}

// Random one-contact problems with rotated, ill-conditioned SPD blocks (condition up to 1e3)
// and μ up to 2: Newton with its exact case-enumeration fallback always converges, the
// enumeration alone also returns a point satisfying the law, and the result obeys the
// Coulomb law directly (r ∈ K, û ∈ K*, r·û = 0).
TEST_CASE("one-contact solver on ill-conditioned coupled blocks", "[solvers][block_gauss_seidel]") {
  split_mix64 rng(41);
  for (int k = 0; k < 3000; ++k) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = rng.uniform() - 0.5;
    const Eigen::Matrix3d rotation = Eigen::HouseholderQR<Eigen::Matrix3d>(a).householderQ();
    const Eigen::Vector3d eigenvalues(1, std::pow(1e3, rng.uniform()), std::pow(1e3, rng.uniform()));
    const Eigen::Matrix3d w = rotation * eigenvalues.asDiagonal() * rotation.transpose();
    const Eigen::Vector3d b = Eigen::Vector3d(2 * rng.uniform() - 1.5, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1);
    const double mu = 2 * rng.uniform();
    const Eigen::Vector3d start(rng.uniform(), rng.uniform() - 0.5, rng.uniform() - 0.5);
    const auto result = solvers::solve_one_contact(w, b, mu, start, {});
    CHECK(result.converged);
    const local_problem p = make_problem(w, b, Eigen::VectorXd::Constant(1, mu));
    check_complementarity(p, result.reaction, 1e-9 * w.norm() * std::max(1.0, result.reaction.squaredNorm()));
    Eigen::Vector3d enumerated;
    REQUIRE(solvers::detail::enumerate_cases(w, b, mu, start, enumerated));
    CHECK(solvers::detail::local_residual(w, b, mu, enumerated) <= 1e-9 * w.norm() * std::max(1.0, enumerated.norm()));
  }
}

namespace {

// A small pile of rotating spheres (three spheres on a wall and on each other), as the
// matrix-free contact_problem of the engine, and the same problem assembled: W's columns are
// the local velocities produced by unit impulses (W_αβ = H_αᵀ M⁻¹ H_β).
struct sphere_pile {
  using record = contact::contact_record<double, 3, true>;
  std::vector<record> contacts;
  std::vector<vec3<double>> free_velocity, free_spin, velocity, spin, q;
  local_problem assembled;

  sphere_pile() {
    const std::vector<double> mass{1.0, 2.0, 0.7}, radius{0.5, 0.6, 0.4};
    const std::uint32_t wall = 3;
    struct pair_data {
      std::uint32_t a, b;
      vec3<double> normal;
      double bias, mu;
    };
    const std::vector<pair_data> pairs{{0, wall, {0, 0, 1}, 0.0, 0.5},
                                       {1, wall, {0, 0.1, 1}, 0.05, 0.3},
                                       {1, 0, {0.8, 0, 0.6}, 0.0, 0.4},
                                       {2, 0, {-0.3, 0.2, 1}, 0.0, 0.6},
                                       {2, 1, {-0.7, 0.1, 0.7}, 0.02, 0.2}};
    for (const pair_data& pd : pairs) {
      record c{};
      c.a = pd.a;
      c.b = pd.b;
      c.normal = pd.normal.normalized();
      c.tangent.t = math::any_orthogonal_unit(c.normal);
      c.inverse_mass_a = 1 / mass[pd.a];
      c.inverse_mass_b = pd.b == wall ? 0.0 : 1 / mass[pd.b];
      c.levers.lever_a = radius[pd.a];
      c.levers.lever_b = pd.b == wall ? 0.0 : radius[pd.b];
      c.levers.spin_a = radius[pd.a] / (0.4 * mass[pd.a] * radius[pd.a] * radius[pd.a]);
      c.levers.spin_b = pd.b == wall ? 0.0 : radius[pd.b] / (0.4 * mass[pd.b] * radius[pd.b] * radius[pd.b]);
      c.bias = pd.bias;
      c.tangent.friction = pd.mu;
      c.impulse.setZero();
      contacts.push_back(c);
    }
    free_velocity = {{0.3, 0, -1}, {-0.2, 0.4, -0.5}, {0.5, -0.1, -2}, {0, 0, 0}};
    free_spin = {{0, 1, 0}, {0.5, 0, -0.2}, {0, 0, 3}, {0, 0, 0}};
    const std::size_t n = contacts.size();
    Eigen::MatrixXd w(3 * n, 3 * n);
    for (std::size_t b = 0; b < n; ++b)
      for (int j = 0; j < 3; ++j) {
        velocity.assign(4, vec3<double>::Zero());
        spin.assign(4, vec3<double>::Zero());
        problem().apply_impulse(contacts[b], vec3<double>::Unit(j));
        for (std::size_t a = 0; a < n; ++a)
          w.block<3, 1>(Eigen::Index(3 * a), Eigen::Index(3 * b + std::size_t(j))) = problem().local_velocity(contacts[a]);
      }
    velocity = free_velocity;
    spin = free_spin;
    Eigen::VectorXd qv(3 * n), mu(n);
    for (std::size_t a = 0; a < n; ++a) {
      record& c = contacts[a];
      const Eigen::Matrix3d waa = w.block<3, 3>(Eigen::Index(3 * a), Eigen::Index(3 * a));
      c.inverse_w_n = 1 / waa(0, 0);
      c.tangent.inverse_w_t = 1 / waa(1, 1);
      q.push_back(problem().local_velocity(c) + vec3<double>(c.bias, 0, 0));
      qv.segment<3>(Eigen::Index(3 * a)) = q.back();
      mu[Eigen::Index(a)] = c.tangent.friction;
    }
    assembled = make_problem(w, qv, mu);
  }
  contact::contact_problem<record> problem() { return {contacts, q, velocity, spin}; }
  // Sets the impulses and the accumulators v = v_free + M⁻¹ Σ H p to match.
  void set_impulses(const Eigen::VectorXd& r) {
    velocity = free_velocity;
    spin = free_spin;
    for (std::size_t a = 0; a < contacts.size(); ++a) {
      contacts[a].impulse = r.segment<3>(Eigen::Index(3 * a));
      problem().apply_impulse(contacts[a], contacts[a].impulse);
    }
  }
  Eigen::VectorXd impulses() const {
    Eigen::VectorXd r(3 * contacts.size());
    for (std::size_t a = 0; a < contacts.size(); ++a) r.segment<3>(Eigen::Index(3 * a)) = contacts[a].impulse;
    return r;
  }
};

}  // namespace

// Sphere contacts have diagonal isotropic W_αα, so one stored-Delassus sweep in fixed order
// is the engine's matrix-free NLGS sweep, the LMGC90 norms agree, and both reach one solution.
TEST_CASE("stored-Delassus NLGS matches the matrix-free sphere NLGS", "[solvers][block_gauss_seidel]") {
  sphere_pile pile;
  for (std::size_t a = 0; a < pile.contacts.size(); ++a)
    REQUIRE(solvers::detail::is_diagonal_isotropic(pile.assembled.delassus.diagonal_block(a)));
  Eigen::VectorXd r0(15);
  r0 << 0.5, 0.1, 0, 0.2, 0, 0.05, 0.3, 0, 0, 0.1, -0.02, 0.01, 0, 0, 0;
  pile.set_impulses(r0);
  using nlgs = solvers::nonlinear_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed>;
  using bgs = block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed>;

  // Measures at the same iterate: LMGC90 norms and the natural map.
  const convergence_measures m_free = nlgs::measure(pile.problem());
  bgs solver;
  bgs::parameters params;
  const convergence_measures m_block = solver.measure(pile.assembled, r0, params);
  CHECK(m_block.loaded_contacts == m_free.loaded_contacts);
  CHECK(m_block.mean_dv_or == Approx(m_free.mean_dv_or).epsilon(1e-12));
  CHECK(m_block.quad_dv == Approx(m_free.quad_dv).epsilon(1e-12));
  CHECK(m_block.maxm_dv == Approx(m_free.maxm_dv).epsilon(1e-12));
  CHECK(m_block.quad_dvr == Approx(m_free.quad_dvr).epsilon(1e-12));
  CHECK(m_block.maxm_dvr == Approx(m_free.maxm_dvr).epsilon(1e-12));
  CHECK(m_block.natural_map_error == Approx(m_free.natural_map_error).epsilon(1e-12));

  // One sweep each, in contact order.
  nlgs::parameters one;
  one.sweeps_per_check = 1;
  one.max_checks = 1;
  (void)nlgs{}.solve(pile.problem(), one);
  params.sweeps_per_check = 1;
  params.max_checks = 1;
  Eigen::VectorXd r = r0;
  (void)solver.solve(pile.assembled, r, params);
  CHECK((r - pile.impulses()).norm() < 1e-13 * r.norm());

  // To convergence: the same solution, which satisfies the law.
  params.sweeps_per_check = 5;
  params.max_checks = 1000;
  params.tolerance = 1e-12;
  const solve_report report = solver.solve(pile.assembled, r, params);
  CHECK(report.converged);
  CHECK(report.measures.natural_map_error < 1e-12);
  check_complementarity(pile.assembled, r, 1e-11);
  one.tolerance = 1e-12;
  one.sweeps_per_check = 5;
  one.max_checks = 1000;
  pile.set_impulses(r0);
  CHECK(nlgs{}.solve(pile.problem(), one).converged);
  CHECK((r - pile.impulses()).norm() < 1e-9 * r.norm());
}

// Dense coupling everywhere (two rigid bodies, six contacts, random H, so every W_αβ and every
// W_αα is full): block NLGS, in fixed and shuffled order and under-relaxed, drives the
// natural-map error below 1e-10, and the result satisfies the Coulomb law directly.
TEST_CASE("coupled non-diagonal problem solved to natural-map error 1e-10", "[solvers][block_gauss_seidel]") {
  split_mix64 rng(29);
  const int dofs = 12, n = 6;
  Eigen::MatrixXd h(dofs, 3 * n);
  for (int i = 0; i < dofs; ++i)
    for (int j = 0; j < 3 * n; ++j) h(i, j) = rng.uniform() - 0.5;
  Eigen::VectorXd inverse_mass(dofs);
  for (int i = 0; i < dofs; ++i) inverse_mass[i] = 0.5 + rng.uniform();
  // 18 unknowns on 12 DOFs: W = Hᵀ M⁻¹ H is only semi-definite; add a compliance 0.1 I so the
  // solution is unique and the comparison between orders meaningful.
  const Eigen::MatrixXd w = h.transpose() * inverse_mass.asDiagonal() * h + 0.1 * Eigen::MatrixXd::Identity(3 * n, 3 * n);
  Eigen::VectorXd q(3 * n), mu(n);
  for (int a = 0; a < n; ++a) {
    q.segment<3>(3 * a) = Eigen::Vector3d(-1 + 1.2 * rng.uniform(), rng.uniform() - 0.5, rng.uniform() - 0.5);
    mu[a] = 0.2 + 0.6 * rng.uniform();
  }
  const local_problem p = make_problem(w, q, mu);
  for (std::size_t a = 0; a < p.contact_count(); ++a)
    REQUIRE_FALSE(solvers::detail::is_diagonal_isotropic(p.delassus.diagonal_block(a)));

  Eigen::VectorXd reference;
  {
    block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed> solver;
    decltype(solver)::parameters params;
    params.tolerance = 1e-11;
    params.sweeps_per_check = 5;
    const solve_report report = solver.solve(p, reference, params);
    REQUIRE(report.converged);
    CHECK(report.measures.natural_map_error < 1e-10);
    CHECK(solvers::natural_map_error(p, reference) < 1e-10);
    CHECK(report.measures.loaded_contacts >= 2);
    CHECK(report.measures.quad_dv < 1e-8);
    check_complementarity(p, reference, 1e-9);
  }
  for (const double omega : {1.0, 0.8}) {
    for (const auto method : {solvers::local_method::alart_curnier_newton, solvers::local_method::projected_fixed_point}) {
      block_gauss_seidel<solvers::criteria::natural_map, solvers::order::shuffled> solver;
      decltype(solver)::parameters params;
      params.tolerance = 1e-11;
      params.sweeps_per_check = 5;
      params.relaxation = omega;
      params.seed = 7;
      params.local.method = method;
      Eigen::VectorXd r;
      const solve_report report = solver.solve(p, r, params);
      CHECK(report.converged);
      check_complementarity(p, r, 1e-9);
      CHECK((r - reference).norm() < 1e-8 * reference.norm());
      // The shuffled order comes from the seed only: a second run repeats the first bit for bit.
      Eigen::VectorXd again;
      CHECK(solver.solve(p, again, params).iterations == report.iterations);
      CHECK(again == r);
    }
  }
}

// The coloured order (colours of W's sparsity, a fresh colour sequence per sweep) solves the same
// problem: on 600 point masses with 2 000 contacts and a compliance 0.05 I (a unique solution),
// the fixed, shuffled and coloured orders reach natural-map error 1e-11 and one solution, which
// satisfies the Coulomb law; the coloured order is reproducible from its seed.
TEST_CASE("coloured block NLGS reaches the solution of the fixed order", "[solvers][block_gauss_seidel]") {
  const local_problem p = test::make_point_mass_problem(600, 2000, 0.05, 11).problem;
  const auto solve = [&](auto solver, Eigen::VectorXd& r) {
    typename decltype(solver)::parameters params;
    params.tolerance = 1e-11;
    params.sweeps_per_check = 5;
    params.seed = 3;
    return solver.solve(p, r, params);
  };
  Eigen::VectorXd fixed, shuffled, coloured, again;
  const solve_report by_fixed = solve(block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed>{}, fixed);
  const solve_report by_shuffled =
      solve(block_gauss_seidel<solvers::criteria::natural_map, solvers::order::shuffled>{}, shuffled);
  using coloured_solver = block_gauss_seidel<solvers::criteria::natural_map, solvers::order::coloured>;
  const solve_report by_colour = solve(coloured_solver{}, coloured);
  INFO("sweeps: fixed " << by_fixed.iterations << ", shuffled " << by_shuffled.iterations << ", coloured "
                        << by_colour.iterations);
  REQUIRE(by_fixed.converged);
  REQUIRE(by_shuffled.converged);
  REQUIRE(by_colour.converged);
  CHECK(by_fixed.measures.loaded_contacts > 500);
  CHECK(solvers::natural_map_error(p, coloured) < 1e-11);
  // The natural map bounds ‖F‖ by 1e-11 × S, S = max(‖q‖, ‖r‖, ‖u‖); a contact's violation of
  // the law is at most about ‖F‖ times its own |r| + |u| (≤ S), hence the scale S² below.
  const double scale = std::max({p.free_velocity.norm(), coloured.norm(), solvers::local_velocity(p, coloured).norm()});
  INFO("scale " << scale);
  check_complementarity(p, coloured, 1e-11 * scale * scale);
  CHECK((coloured - fixed).norm() < 1e-8 * fixed.norm());
  CHECK((shuffled - fixed).norm() < 1e-8 * fixed.norm());
  CHECK(solve(coloured_solver{}, again).iterations == by_colour.iterations);
  CHECK(again == coloured);
}

// The LMGC90 criterion policies drive the same solver: QM/16 at a tight tolerance also ends
// at a point whose natural-map error is small; the report counts sweeps and checks.
TEST_CASE("LMGC90 criteria drive block NLGS", "[solvers][block_gauss_seidel]") {
  sphere_pile pile;
  block_gauss_seidel<solvers::criteria::qm16, solvers::order::shuffled> solver;
  decltype(solver)::parameters params;
  params.tolerance = 1e-10;
  params.sweeps_per_check = 3;
  Eigen::VectorXd r;
  const solve_report report = solver.solve(pile.assembled, r, params);
  CHECK(report.converged);
  CHECK(report.iterations == 3 * report.checks);
  CHECK(report.measures.natural_map_error < 1e-8);
  CHECK_THROWS_AS(solver.solve(pile.assembled, r, {.tolerance = -1.0}), moreau::error);
  Eigen::VectorXd wrong(4);
  CHECK_THROWS_AS(solver.solve(pile.assembled, wrong, params), moreau::error);
}
