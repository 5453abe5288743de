// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
struct hertz_verlet : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
};
struct spring_verlet : defaults<double> {
  using contact_law = contact::linear_spring_dashpot;
  using integrator = integrators::velocity_verlet;
};
struct spring_euler : spring_verlet {
  using integrator = integrators::symplectic_euler;
};

struct drop_result {
  double rebound;       // v_after / v_before
  double contact_time;  // [s]
  double peak_force;    // [N]
  double position;      // z at the end [m]
};

// A sphere (r = 50 µm, glass 2500 kg/m³) hits a plane normally at v0 without gravity.
template <class Config>
drop_result drop(const typename Config::contact_law::parameters& law, double restitution, double dt, double t_end) {
  world<Config> w{{.gravity = {0, 0, 0}, .contact_law = law}};
  const auto m = w.add_material({.density = 2500});
  w.set_interaction(m, m, {.friction = 0.3, .restitution = restitution});
  w.add(boundaries::plane<double>{}, m);
  const double r = 5e-5, v0 = 1.0;
  w.add_body({r}, {.position = {0, 0, r + 1e-7}, .velocity = {0, 0, -v0}, .material = m});
  drop_result out{0, 0, 0, 0};
  const auto steps = static_cast<long>(std::llround(t_end / dt));
  for (long k = 0; k < steps; ++k) {
    w.step(dt);
    if (!w.contacts().empty()) {
      out.contact_time += dt;
      out.peak_force = std::max(out.peak_force, w.contacts()[0].force.z());
    }
  }
  out.rebound = w.bodies().velocity[0].z() / v0;
  out.position = w.bodies().position[0].z();
  return out;
}
constexpr double mass = 2500 * 4.0 / 3.0 * math::pi<double> * 5e-5 * 5e-5 * 5e-5;
}  // namespace

// The damping of both laws is set from e: the rebound velocity ratio is e within 2 %.
TEST_CASE("compliant laws rebound with the restitution they were given", "[compliant][physics]") {
  for (const double e : {0.5, 0.9}) {
    CAPTURE(e);
    const auto hertz = drop<hertz_verlet>({.young_modulus = 7e10}, e, 2e-9, 2e-6);
    CHECK(hertz.rebound == Approx(e).epsilon(0.02));
    const auto spring = drop<spring_verlet>({.normal_stiffness = 1e4}, e, 1e-8, 5e-6);
    CHECK(spring.rebound == Approx(e).epsilon(0.02));
  }
}

// Hertz theory for an elastic impact of a sphere on a plane of the same material:
// δ_max = (15 m* v²/(16 E* √R*))^{2/5}, F_max = (4/3) E* √R* δ_max^{3/2},
// t_c = 2.94 δ_max/v  (Johnson, Contact Mechanics, §11.4).
TEST_CASE("Hertz contact duration and peak force match Hertz theory", "[compliant][physics]") {
  const contact::hertz_mindlin::parameters law{.young_modulus = 7e10, .poisson_ratio = 0.3};
  const auto hit = drop<hertz_verlet>(law, 1.0, 1e-10, 1e-6);
  const double e_star = contact::hertz_mindlin::effective_young(law), r_star = 5e-5, v = 1.0;
  const double delta_max = std::pow(15 * mass * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta_max, 1.5);
  const double t_c = 2.94 * delta_max / v;
  CHECK(hit.peak_force == Approx(f_max).epsilon(0.02));
  CHECK(hit.contact_time == Approx(t_c).epsilon(0.02));
  CHECK(hit.rebound == Approx(1.0).epsilon(1e-3));
}

// Order of convergence on an elastic linear-spring collision: halving Δt divides the
// position error at a fixed time by ~4 for velocity Verlet (order 2) and ~2 for symplectic
// Euler (order 1).
TEST_CASE("velocity Verlet is second order, symplectic Euler first order", "[compliant][integrator]") {
  const contact::linear_spring_dashpot::parameters law{.normal_stiffness = 1e4};
  const double t_end = 4e-6;
  const double reference = drop<spring_verlet>(law, 1.0, 1e-11, t_end).position;
  const auto error = [&](auto config_tag, double dt) {
    using C = decltype(config_tag);
    return std::abs(drop<C>(law, 1.0, dt, t_end).position - reference);
  };
  const double v1 = error(spring_verlet{}, 2e-9), v2 = error(spring_verlet{}, 1e-9), v3 = error(spring_verlet{}, 5e-10);
  INFO("Verlet errors " << v1 << " " << v2 << " " << v3);
  const double verlet_order = std::log2(v1 / v3) / 2;  // over two halvings: the kink at δ = 0 makes single ratios wobble
  CHECK(verlet_order > 1.8);
  CHECK(verlet_order < 2.3);
  const double e1 = error(spring_euler{}, 4e-9), e2 = error(spring_euler{}, 2e-9);
  INFO("Euler errors " << e1 << " " << e2);
  CHECK(e1 / e2 > 1.5);
  CHECK(e1 / e2 < 3.0);
}
