// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

using namespace moreau;

namespace {
using record = contact::contact_record<double, 3, false>;
record make_contact(std::uint32_t a, std::uint32_t b, double inv_mass_a, double inv_mass_b, double mu) {
  record c{};
  c.a = a;
  c.b = b;
  c.normal = vec3<double>::UnitZ();
  c.tangent.t = vec3<double>::UnitX();
  c.inverse_mass_a = inv_mass_a;
  c.inverse_mass_b = inv_mass_b;
  c.inverse_w_n = 1.0 / (inv_mass_a + inv_mass_b);
  c.tangent.inverse_w_t = c.inverse_w_n;
  c.tangent.friction = mu;
  c.impulse.setZero();
  return c;
}
}  // namespace

// LMGC90 norms on a one-contact problem computed by hand: body of mass 2 on a wall, moving
// down at 1 m/s (w = 1/2), current impulse r⁰ = (0.5, 0, 0), exact r¹ = (2, 0, 0):
// Δv = W(r⁰ − r¹) = −0.75, r̄ = 1.25, DVDV = 0.5625, DVDVRR = 0.87890625, DVoR = −0.9375,
// WRR = ½(0.125 + 2) = 1.0625, WRWR = ½(0.0625 + 1) = 0.53125, N = 1.
TEST_CASE("LMGC90 convergence norms match their definitions", "[solvers][criteria]") {
  std::vector<record> contacts{make_contact(0, 1, 0.5, 0.0, 0.0)};
  contacts[0].impulse = {0.5, 0, 0};
  std::vector<vec3<double>> velocity{vec3<double>(0, 0, -1.0 + 0.5 * 0.5), vec3<double>::Zero()};
  std::vector<vec3<double>> q{vec3<double>(-1, 0, 0)};
  contact::contact_problem<record> problem{contacts, q, velocity, {}};
  const auto m = solvers::nonlinear_gauss_seidel<>::measure(problem);
  CHECK(m.loaded_contacts == 1);
  const double quad_wr = std::sqrt(0.53125), mean_wrr = 1.0625;
  CHECK(m.quad_dv == Approx(std::sqrt(0.5625) / quad_wr));
  CHECK(m.maxm_dv == Approx(std::sqrt(0.5625) / quad_wr));
  CHECK(m.quad_dvr == Approx(std::sqrt(0.87890625) / mean_wrr));
  CHECK(m.mean_dv_or == Approx(-0.9375 / 1.0625));
  // Natural map at r⁰: u = W r + q = 0.25 − 1 = −0.75 → F = r − max(0, r − u) = 0.5 − 1.25 = −0.75;
  // normalised by max(‖q‖ = 1, ‖r‖ = 0.5, ‖u‖ = 0.75) = 1.
  CHECK(m.natural_map_error == Approx(0.75));
}

// A stack: wall – body 0 – body 1 – body 2 under a downward free velocity. NLGS converges to
// the unique solution p = (3, 2, 1)·m·v_down for equal masses; at the solution every norm
// vanishes and the natural-map error is at round-off.
TEST_CASE("NLGS solves a stacked problem and the criteria agree at convergence", "[solvers][nlgs]") {
  const double m = 2.0, v = 0.5;
  std::vector<record> contacts{make_contact(0, 3, 1 / m, 0, 0.3), make_contact(1, 0, 1 / m, 1 / m, 0.3),
                               make_contact(2, 1, 1 / m, 1 / m, 0.3)};
  std::vector<vec3<double>> velocity(4, vec3<double>(0, 0, -v));
  velocity[3].setZero();
  std::vector<vec3<double>> q;
  contact::contact_problem<record> problem{contacts, q, velocity, {}};
  for (const auto& c : contacts) q.push_back(problem.local_velocity(c));
  problem.free_velocity = q;
  using solver = solvers::nonlinear_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed>;
  const auto report = solver{}.solve(problem, {.tolerance = 1e-12, .sweeps_per_check = 5, .max_checks = 100});
  CHECK(report.converged);
  CHECK(report.measures.natural_map_error < 1e-12);
  CHECK(report.measures.quad_dv < 1e-10);
  CHECK(report.iterations == 1 + 5 * (report.checks - 1));  // a check after the first sweep, then every 5
  CHECK(contacts[0].impulse[0] == Approx(3 * m * v).epsilon(1e-10));
  CHECK(contacts[1].impulse[0] == Approx(2 * m * v).epsilon(1e-10));
  CHECK(contacts[2].impulse[0] == Approx(1 * m * v).epsilon(1e-10));
  for (int i = 0; i < 3; ++i) CHECK(velocity[std::size_t(i)].norm() < 1e-10);
  CHECK(solvers::criteria::qm16::converged(report.measures, 1e-8));
}

// The cap on checks is honoured and non-convergence is reported, not hidden.
TEST_CASE("NLGS reports non-convergence when the sweep budget is too small", "[solvers][nlgs]") {
  std::vector<record> contacts;
  const int n = 30;
  for (int i = 0; i < n; ++i) contacts.push_back(make_contact(std::uint32_t(i), i == 0 ? std::uint32_t(n) : std::uint32_t(i - 1), 1, i == 0 ? 0 : 1, 0.3));
  std::vector<vec3<double>> velocity(n + 1, vec3<double>(0, 0, -1));
  velocity[n].setZero();
  std::vector<vec3<double>> q;
  contact::contact_problem<record> problem{contacts, q, velocity, {}};
  for (const auto& c : contacts) q.push_back(problem.local_velocity(c));
  problem.free_velocity = q;
  const auto report = solvers::nonlinear_gauss_seidel<>{}.solve(problem, {.tolerance = 1e-10, .sweeps_per_check = 1, .max_checks = 3});
  CHECK_FALSE(report.converged);
  CHECK(report.iterations == 3);
  CHECK(report.error > 1e-10);
}
