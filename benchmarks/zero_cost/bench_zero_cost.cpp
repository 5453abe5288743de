// SPDX-License-Identifier: MIT
// Unused means free (issue #4, #24; STYLE.md §5.4).
// 1. The policy machinery: 4 000 frictionless spheres settling on a floor, 300 steps of 20
//    Gauss–Seidel sweeps in a fixed order, through world<minimal_config> and through the same
//    algorithm written out by hand (baseline/sphere_loop.hpp). The two must end in the same
//    state bit for bit (state hashes); the world's one check a step and the baseline's memory
//    pass (which the world takes inside that check) are timed and left out of both. The world
//    chooses the impact form (IQS or Newton) per contact at run time and the baseline does not:
//    the overhead figure includes that branch (measured at under 1 %, benchmarks/README.md).
// 2. drag::none against drag::quadratic with ρ_air = 0 (same physics): identical states.
// 3. What an unused feature costs: the frictionless, rotation-free, drag-free world against
//    the default one (friction, rotation) on the same bed, time and sizeof.
// Prints key=value lines; the targets: overhead ≤ 5 %, identical states, minimal cheaper.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <moreau/io/state_hash.hpp>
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
struct default_fixed_config : moreau::defaults<double> {  // friction and rotation, the same fixed order
  using solver = minimal_config::solver;
};

constexpr int bodies = 4000, steps = 300, sweeps = 20;
constexpr double dt = 1e-4, r0 = 1e-3;
using clock_type = std::chrono::steady_clock;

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

struct timed {
  double seconds = 0;    // stepping, the left-out part subtracted
  double left_out = 0;   // world: its checks; baseline: its memory pass
  std::uint64_t hash = 0;
  double detection = 0, free_velocity = 0, solve = 0, update = 0;  // per stage, step_report's split
};

template <class Config, class Drag> timed run_world(const Drag& drag) {
  moreau::world<Config> w{{.solver = {.tolerance = 1e-300, .sweeps_per_check = sweeps, .max_checks = 1,
                                      .check_after_first_sweep = false},
                           .drag = drag}};
  const auto m = w.add_material({.density = 2500});
  w.add(moreau::boundaries::plane<double>{}, m);
  lattice([&](const moreau::vec3<double>& x, double r) { w.add_body({r}, {.position = x, .material = m}); });
  timed out;
  const auto t0 = clock_type::now();
  for (int k = 0; k < steps; ++k) {
    const moreau::step_report& r = w.step(dt);
    out.left_out += r.solver.check_seconds;
    out.detection += r.detection_seconds;
    out.free_velocity += r.free_velocity_seconds;
    out.solve += r.solve_seconds - r.solver.check_seconds;
    out.update += r.update_seconds;
  }
  out.seconds = std::chrono::duration<double>(clock_type::now() - t0).count() - out.left_out;
  out.hash = moreau::io::state_hash(w);
  return out;
}

timed run_baseline() {
  baseline::sphere_loop s;
  s.sweeps = sweeps;
  lattice([&](const moreau::vec3<double>& x, double r) { s.add(x, r, 2500); });
  timed out;
  const auto t0 = clock_type::now();
  for (int k = 0; k < steps; ++k) s.step<clock_type>(dt);
  out.left_out = s.seconds.memory;
  out.seconds = std::chrono::duration<double>(clock_type::now() - t0).count() - out.left_out;
  out.detection = s.seconds.detection;
  out.free_velocity = s.seconds.free_velocity;
  out.solve = s.seconds.solve;
  out.update = s.seconds.update;
  // The world's state hash (io/state_hash.hpp) of the same state: bodies, then contact impulses p n.
  moreau::io::fnv1a h;
  h.add(std::uint64_t(s.q.size()));
  for (std::size_t i = 0; i < s.q.size(); ++i) {
    h.add_coefficients(s.q[i]);
    h.add_coefficients(s.v[i]);
  }
  h.add(std::uint64_t(s.contacts().size()));
  for (const auto& c : s.contacts()) h.add_coefficients(baseline::v3(c.p * c.n));
  out.hash = h.value();
  return out;
}

template <class Run> timed best_of(int reps, Run&& run) {
  timed best{1e300, 0, 0};
  for (int k = 0; k < reps; ++k) {
    const timed t = run();
    if (t.seconds < best.seconds) best = t;
  }
  return best;
}
}  // namespace

int main() {
  // 1. Interleaved, best of 3 each, so both meet the same state of a shared machine.
  timed world_run{1e300, 0, 0}, base_run{1e300, 0, 0};
  for (int rep = 0; rep < 3; ++rep) {
    const timed w = run_world<minimal_config>(moreau::drag::none::parameters{});
    if (w.seconds < world_run.seconds) world_run = w;
    const timed b = run_baseline();
    if (b.seconds < base_run.seconds) base_run = b;
  }
  std::printf("bench=zero_cost bodies=%d steps=%d sweeps=%d world_s=%.3f world_checks_s=%.3f baseline_s=%.3f "
              "baseline_memory_s=%.3f identical=%s policy_machinery_overhead_percent=%.1f\n",
              bodies, steps, sweeps, world_run.seconds, world_run.left_out, base_run.seconds, base_run.left_out,
              world_run.hash == base_run.hash ? "yes" : "no",
              100.0 * (world_run.seconds - base_run.seconds) / base_run.seconds);
  std::printf("bench=zero_cost_stages detection_s=%.3f/%.3f free_velocity_and_assembly_s=%.3f/%.3f "
              "solve_without_checks_s=%.3f/%.3f update_s=%.3f/%.3f (world/baseline)\n",
              world_run.detection, base_run.detection, world_run.free_velocity, base_run.free_velocity,
              world_run.solve, base_run.solve, world_run.update, base_run.update);

  // 2. drag::none against quadratic drag in still air of zero density.
  const timed none = best_of(3, [] { return run_world<minimal_config>(moreau::drag::none::parameters{}); });
  const timed quad = best_of(3, [] {
    return run_world<quadratic_config>(moreau::drag::quadratic::parameters{.air_density = 0.0});
  });
  std::printf("bench=drag_none drag_none_s=%.3f drag_quadratic_rho0_s=%.3f identical=%s\n", none.seconds,
              quad.seconds, none.hash == quad.hash ? "yes" : "no");

  // 3. The minimal world against the default (friction, rotation) on the same bed; checks included.
  const timed full = best_of(3, [] { return run_world<default_fixed_config>(moreau::drag::none::parameters{}); });
  std::printf("bench=unused_features minimal_s=%.3f default_s=%.3f default_over_minimal=%.2f "
              "sizeof_world_minimal=%zu sizeof_world_default=%zu sizeof_record_minimal=%zu sizeof_record_default=%zu\n",
              none.seconds + none.left_out, full.seconds + full.left_out,
              (full.seconds + full.left_out) / (none.seconds + none.left_out), sizeof(moreau::world<minimal_config>),
              sizeof(moreau::world<default_fixed_config>), sizeof(moreau::world<minimal_config>::record_type),
              sizeof(moreau::world<default_fixed_config>::record_type));
}
