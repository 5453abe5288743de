// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/random.hpp>
#include <moreau/solvers/local_solve.hpp>

using namespace moreau;

// Projection onto the Coulomb cone: idempotent, inside points unchanged, polar-cone points
// to zero, and r − Π(r) orthogonal to Π(r) (Moreau's decomposition).
TEST_CASE("projection onto the Coulomb cone", "[contact][cone]") {
  split_mix64 rng(11);
  for (int k = 0; k < 5000; ++k) {
    const double mu = 2.0 * rng.uniform();
    const vec3<double> r{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
    const vec3<double> p = math::project_onto_cone(r, mu);
    CHECK(std::hypot(p[1], p[2]) <= mu * p[0] + 1e-14);
    CHECK((math::project_onto_cone(p, mu) - p).norm() < 1e-14);
    CHECK(std::abs((r - p).dot(p)) < 1e-14);
  }
  CHECK(math::project_onto_cone(vec3<double>{1, 0.1, 0}, 0.5) == vec3<double>(1, 0.1, 0));
  CHECK(math::project_onto_cone(vec3<double>{-1, 0.1, 0}, 0.5) == vec3<double>::Zero());
  // μ = 0, the cone is the half-line r_T = 0, r_n ≥ 0: a pull on the axis projects to zero
  // (ρ = 0 ≤ μ r_n = −0 once let it through unchanged), a push with a tangent loses the tangent.
  CHECK(math::project_onto_cone(vec3<double>{-1, 0, 0}, 0.0) == vec3<double>::Zero());
  CHECK(math::project_onto_cone(vec3<double>{2, 0.3, -0.4}, 0.0) == vec3<double>(2, 0, 0));
  CHECK(math::project_onto_cone(vec3<double>{-1, 0, 0}, 0.5) == vec3<double>::Zero());
}

// The exact local solve for diagonal W: the result satisfies Signorini–Coulomb for the single
// contact, i.e. u' = u + W(p − p_old) + bias e_N is ≥ 0 normally, complementary to p_n, and
// either sticking (u'_T = 0, inside the cone) or sliding (on the cone, opposite to u'_T).
TEST_CASE("exact local solution for a diagonal sphere contact", "[contact][local_solve]") {
  split_mix64 rng(5);
  using record = contact::contact_record<double, 3, true>;
  int sticking = 0, sliding = 0, open = 0;
  for (int k = 0; k < 5000; ++k) {
    record c{};
    c.inverse_w_n = 0.5 + rng.uniform();
    c.tangent.inverse_w_t = c.inverse_w_n / 3.5;
    c.tangent.friction = 0.8 * rng.uniform();
    c.bias = 0.2 * rng.uniform();
    c.impulse = {rng.uniform(), 0.2 * (rng.uniform() - 0.5), 0.2 * (rng.uniform() - 0.5)};
    const vec3<double> u{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
    const vec3<double> p = solvers::local_solution(c, u);
    const vec3<double> w{1 / c.inverse_w_n, 1 / c.tangent.inverse_w_t, 1 / c.tangent.inverse_w_t};
    const vec3<double> u_new = u + w.cwiseProduct(p - c.impulse) + vec3<double>(c.bias, 0, 0);
    const double mu = c.tangent.friction;
    CHECK(p[0] >= 0.0);
    CHECK(u_new[0] >= -1e-12);
    CHECK(std::abs(p[0] * u_new[0]) < 1e-12);
    const double pt = std::hypot(p[1], p[2]), ut = std::hypot(u_new[1], u_new[2]);
    CHECK(pt <= mu * p[0] * (1 + 1e-12) + 1e-15);
    if (p[0] == 0.0) {
      ++open;
    } else if (ut < 1e-12) {
      ++sticking;
    } else {
      ++sliding;
      CHECK(pt == Approx(mu * p[0]).epsilon(1e-12));
      CHECK(p[1] * u_new[1] + p[2] * u_new[2] == Approx(-pt * ut).epsilon(1e-9));  // opposite directions
    }
  }
  CHECK(sticking > 100);
  CHECK(sliding > 100);
  CHECK(open > 100);
}
