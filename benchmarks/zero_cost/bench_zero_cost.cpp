// SPDX-License-Identifier: MIT
// Abstraction penalty of the policy machinery (issue #4, STYLE.md §5.4): the same
// frictionless, drag-free, observer-free scene — 4000 spheres settling on a floor — stepped by
// world<minimal_config> and by the hand-written loop of baseline/sphere_loop.hpp, both with
// 20 Gauss–Seidel sweeps per step in a fixed order. The world's convergence check (one per
// step, max_checks = 1) is timed by the solver and subtracted: it has no baseline counterpart.
// Prints  policy_machinery_overhead_percent=…  and the results of both (they must agree).
// Second part: drag::none against drag::quadratic with ρ_air = 0 (same physics): identical
// states, and the `none` build not slower.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <moreau/moreau.hpp>

#include "../baseline/sphere_loop.hpp"

namespace {
struct minimal_config : moreau::defaults<double> {
  using contact_law = moreau::contact::frictionless;
  using kinematics = moreau::translation_only;
  using solver = moreau::solvers::nonlinear_gauss_seidel<moreau::solvers::criteria::qm16, moreau::solvers::order::fixed>;
};
struct quadratic_config : minimal_config {
  using drag = moreau::drag::quadratic;
};

constexpr int bodies = 4000, steps = 300, sweeps = 20;
constexpr double dt = 1e-4, r0 = 1e-3;

template <class Add> void lattice(Add&& add) {
  moreau::split_mix64 rng(3);
  const int side = 20;
  for (int k = 0; k < bodies; ++k) {
    const int i = k % side, j = (k / side) % side, l = k / (side * side);
    add(moreau::vec3<double>{2.2 * r0 * i + 0.1 * r0 * rng.uniform(), 2.2 * r0 * j + 0.1 * r0 * rng.uniform(),
                             r0 + 2.2 * r0 * l},
        r0 * (0.8 + 0.2 * rng.uniform()));
  }
}

template <class Config, class Drag> double run_world(const Drag& drag, double& check_seconds, double& z_sum) {
  moreau::world<Config> w{{.solver = {.tolerance = 1e-300, .sweeps_per_check = sweeps, .max_checks = 1,
                                      .check_after_first_sweep = false},
                           .drag = drag}};
  const auto m = w.add_material({.density = 2500});
  w.add(moreau::boundaries::plane<double>{}, m);
  lattice([&](const moreau::vec3<double>& x, double r) { w.add_body({r}, {.position = x, .material = m}); });
  check_seconds = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) check_seconds += w.step(dt).solver.check_seconds;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  z_sum = 0;
  for (const auto& x : w.bodies().position) z_sum += x.z();
  return seconds;
}

double run_baseline(double& z_sum) {
  baseline::sphere_loop s;
  s.sweeps = sweeps;
  lattice([&](const moreau::vec3<double>& x, double r) { s.add({x.x(), x.y(), x.z()}, r, 2500); });
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) s.step(dt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  z_sum = 0;
  for (const auto& x : s.q) z_sum += x.z;
  return seconds;
}
}  // namespace

int main() {
  double best_world = 1e300, best_base = 1e300, checks = 0, z_world = 0, z_base = 0;
  for (int rep = 0; rep < 3; ++rep) {
    double c = 0;
    const double tw = run_world<minimal_config>(moreau::drag::none::parameters{}, c, z_world) - 0;
    best_world = std::min(best_world, tw - c);
    checks = c;
    best_base = std::min(best_base, run_baseline(z_base));
  }
  std::printf("bodies=%d steps=%d sweeps=%d world_s=%.3f (checks %.3f s excluded) baseline_s=%.3f "
              "mean_z_world=%.9e mean_z_baseline=%.9e\n",
              bodies, steps, sweeps, best_world, checks, best_base, z_world / bodies, z_base / bodies);
  std::printf("policy_machinery_overhead_percent=%.1f\n", 100.0 * (best_world - best_base) / best_base);

  double t_none = 1e300, t_quad = 1e300, z_none = 0, z_quad = 0, c = 0;
  for (int rep = 0; rep < 3; ++rep) {
    t_none = std::min(t_none, run_world<minimal_config>(moreau::drag::none::parameters{}, c, z_none));
    t_quad = std::min(t_quad, run_world<quadratic_config>(moreau::drag::quadratic::parameters{.air_density = 0.0}, c, z_quad));
  }
  std::printf("drag_none_s=%.3f drag_quadratic_rho0_s=%.3f identical_states=%s none_not_slower=%s\n", t_none, t_quad,
              z_none == z_quad ? "yes" : "no", t_none <= t_quad * 1.02 ? "yes" : "no");
}
