// SPDX-License-Identifier: MIT
// Stiff and extreme cases of the NSCD core (issue #8): each asserts no NaN, bounded energy,
// bounded interpenetration and the expected macroscopic answer.
#include <catch2/catch.hpp>

#include <cmath>

#include "../nscd/support.hpp"

using namespace moreau;

namespace {
template <class W> bool all_finite(const W& w) {
  for (std::size_t i = 0; i < w.body_count(); ++i)
    if (!math::all_finite(w.bodies().position[i]) || !math::all_finite(w.bodies().velocity[i])) return false;
  return true;
}
}  // namespace

// A 1000 m/s bead (r = 60 µm) at the largest step the guard allows (‖v‖Δt = 0.5 r): it never
// crosses the target plane (normal incidence) nor the canon wall (grazing, 1° off the axis).
// Detection at q_m with the alert 2(v_max + gΔt)Δt catches the contact before it can tunnel.
TEST_CASE("no tunnelling at 1000 m/s at the largest step the guard allows", "[stability][speed]") {
  const double r = 60e-6, v = 1000.0, dt = 0.4999 * r / v;
  SECTION("normal incidence on the target") {
    world<defaults<double>> w{{.gravity = {0, 0, 0}}};
    const auto m = w.add_material({.density = 4100});
    w.add(boundaries::plane<double>{.point = {0, 0, -1e-3}, .normal = {0, 0, 1}}, m);
    w.add_body({r}, {.position = {0, 0, 0}, .velocity = {0, 0, -v}, .material = m});
    double min_gap = 1;
    for (int k = 0; k < 200; ++k) {
      w.step(dt);
      min_gap = std::min(min_gap, w.bodies().position[0].z() - r + 1e-3);
    }
    CHECK(all_finite(w));
    CHECK(min_gap > -1e-3 * r);  // IQS: lands without overlap beyond round-off
    CHECK(std::abs(w.bodies().velocity[0].z()) < 1e-9);
  }
  SECTION("grazing incidence on the canon wall") {
    world<defaults<double>> w{{.gravity = {0, 0, 0}, .contact_law = {.friction = 0.4}}};
    const auto m = w.add_material({.density = 4100});
    const double R = 0.38e-3;
    w.add(boundaries::cylinder<double>{.origin = {0, 0, -0.1}, .axis = {0, 0, 1}, .radius = R, .length = 0.2}, m);
    const double angle = math::pi<double> / 180;
    w.add_body({r}, {.position = {0, 0, 0}, .velocity = {v * std::sin(angle), 0, -v * std::cos(angle)}, .material = m});
    double max_radial = 0;
    for (int k = 0; k < 400; ++k) {
      w.step(dt);
      max_radial = std::max(max_radial, std::hypot(w.bodies().position[0].x(), w.bodies().position[0].y()));
    }
    CHECK(all_finite(w));
    CHECK(max_radial <= R - r + 1e-3 * r);
    CHECK(w.bodies().velocity[0].norm() <= v * (1 + 1e-12));  // friction only removes energy
  }
}

// A light bead squeezed between two heavy ones on a floor (mass ratios 1e-6 … 1e6). For
// ratios within 1e±3 the solver converges at once and the floor carries the total weight. At
// 1e∓6 a light body between two contacts makes Gauss–Seidel contract by only ~1 − 2·1e-6 per
// sweep (W of both contacts ≈ 1/m_light, nearly singular together): with NLGS alone the first
// steps report non-convergence (once per step, in the report), the warm start reaches the
// weight within 1e-4 after 800 steps, and the overlap creeps to ~0.4 % of r (measured). The
// automatic solver hands those steps over (semi-smooth Newton on the stored W; at 1e-8 it hands
// over at 1e±3 too): every step converges from the first, and after 50 steps the overlap is
// 4.2e-6 r (1e-6) and 5.2e-7 r (1e6) where NLGS alone leaves 2.2e-3 r and 2.4e-3 r (measured).
// The floor reaction is then within 7.4e-4 (1e-6) and 7e-6 (1e6) of the weight: a velocity
// criterion cannot see an impulse error along W's near-null direction (the light bead squeezed
// by both contacts), which it allows up to about cond(W) · tol = 1e6 · 1e-8 = 1e-2.
TEST_CASE("extreme mass ratios: a column heavy-light-heavy carries its weight", "[stability][mass_ratio]") {
  const auto column = [](auto& w, double ratio) {
    const auto heavy = w.add_material({.density = 2500});
    const auto light = w.add_material({.density = 2500 * ratio});
    const auto floor = w.add(boundaries::plane<double>{}, heavy);
    const double r = 1e-3;
    w.add_body({r}, {.position = {0, 0, r}, .material = heavy});
    w.add_body({r}, {.position = {0, 0, 3 * r}, .material = light});
    w.add_body({r}, {.position = {0, 0, 5 * r}, .material = heavy});
    return floor;
  };
  for (const double ratio : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    CAPTURE(ratio);
    const bool hard = ratio < 1e-3 || ratio > 1e3;
    {
      world<test::nlgs_config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 10, .max_checks = 2000}}};
      const auto floor = column(w, ratio);
      const double weight = test::total_mass(w) * test::g;
      const bool first_converged = w.step(1e-4).solver.converged;
      CHECK(first_converged == !hard);
      for (int k = 0; k < (hard ? 1000 : 50); ++k) w.step(1e-4);
      const auto& rep = w.last_report();
      CHECK(rep.solver.converged);
      CHECK(all_finite(w));
      CHECK(w.wall_reaction(floor).z() == Approx(weight).epsilon(hard ? 1e-4 : 1e-6));
      CHECK(rep.max_interpenetration < (hard ? 1e-2 : 1e-6));
    }
    {
      world<test::automatic_config> w{{.solver = {.tolerance = 1e-8, .sweeps_per_check = 10, .max_checks = 2000}}};
      const auto floor = column(w, ratio);
      const double weight = test::total_mass(w) * test::g;
      int unconverged = 0, handed_over = 0;
      for (int k = 0; k < 51; ++k) {
        const auto& rep = w.step(1e-4);
        unconverged += !rep.solver.converged;
        handed_over += rep.solver.finished_by != solver_family::gauss_seidel;
      }
      CHECK(unconverged == 0);
      if (hard) CHECK(handed_over > 0);
      CHECK(all_finite(w));
      CHECK(w.wall_reaction(floor).z() == Approx(weight).epsilon(hard ? 1e-2 : 1e-6));
      CHECK(w.last_report().max_interpenetration < (hard ? 1e-5 : 1e-6));
    }
  }
}

// Deep columns of 10, 20 and 40 beads: the floor reaction is the weight; the number of
// sweeps to QM/16 1e-6 grows with depth (reported).
TEST_CASE("deep columns: reactions match the weight, sweeps grow with depth", "[stability][dense]") {
  int previous_sweeps = 0;
  for (const int layers : {10, 20, 40}) {
    world<test::nlgs_config> w{{.solver = {.tolerance = 1e-6, .sweeps_per_check = 1, .max_checks = 100000,
                                           .check_after_first_sweep = true}}};
    const auto m = w.add_material({.density = 2500});
    const auto floor = w.add(boundaries::plane<double>{}, m);
    const double r = 1e-3;
    for (int i = 0; i < layers; ++i) w.add_body({r}, {.position = {0, 0, r + 2 * r * i}, .material = m});
    const auto& first = w.step(1e-4);  // cold start: the whole column at once
    const int sweeps = first.solver.iterations;
    INFO(layers << " layers: " << sweeps << " sweeps from a cold start");
    CHECK(first.solver.converged);
    CHECK(sweeps > previous_sweeps);
    previous_sweeps = sweeps;
    for (int k = 0; k < 20; ++k) w.step(1e-4);
    CHECK(w.wall_reaction(floor).z() == Approx(test::total_mass(w) * test::g).epsilon(1e-4));
    CHECK(w.last_report().solver.iterations <= 2);  // warm start: converged at the first check
  }
}

// Large steps: a bead dropped on a floor with Δt from 0.1 % to 50 % of r/v at impact stays
// bounded (never below the floor, energy never above the initial); the rest height error
// grows gracefully with Δt (IQS lands at the floor exactly within one step).
TEST_CASE("large steps stay bounded and land on the floor", "[stability][large_steps]") {
  const double r = 1e-3, v = 1.0;
  for (const double fraction : {0.001, 0.01, 0.1, 0.5}) {
    CAPTURE(fraction);
    const double dt = fraction * r / v;
    world<defaults<double>> w{{.gravity = {0, 0, 0}}};
    const auto m = w.add_material({.density = 2500});
    w.add(boundaries::plane<double>{}, m);
    w.add_body({r}, {.position = {0, 0, 3 * r}, .velocity = {0, 0, -v}, .material = m});
    const double e0 = w.kinetic_energy();
    const auto steps = static_cast<int>(std::ceil(4 * r / (v * dt)));
    for (int k = 0; k < steps; ++k) {
      w.step(dt);
      REQUIRE(w.kinetic_energy() <= e0 * (1 + 1e-12));
      REQUIRE(w.bodies().position[0].z() >= r * (1 - 1e-9));
    }
    CHECK(w.bodies().position[0].z() == Approx(r).epsilon(1e-9));
  }
}

// Degenerate geometry: coincident centres (the normal is then +z, deterministic) separate
// freely when one moves (any motion from coincidence separates: no impulse, IQS never pushes
// an overlap out); a sphere exactly on the tube axis or exactly touching the wall gives finite
// results and stays inside.
TEST_CASE("degenerate geometry gives finite, deterministic results", "[stability][degenerate]") {
  world<test::frictionless_config> w{{.gravity = {0, 0, 0}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::cylinder<double>{.origin = {0, 0, -1}, .axis = {0, 0, 1}, .radius = 0.5, .length = 2}, m);
  w.add_body({0.1}, {.position = {0, 0, 0}, .velocity = {0, 0, -1}, .material = m});
  w.add_body({0.1}, {.position = {0, 0, 0}, .material = m});          // coincident, on the axis
  w.add_body({0.125}, {.position = {0.375, 0, 0.5}, .material = m});  // exactly touching the wall
  for (int k = 0; k < 50; ++k) w.step(1e-3);
  CHECK(all_finite(w));
  CHECK(w.bodies().velocity[0].z() == -1.0);
  CHECK(w.bodies().velocity[1].z() == 0.0);
  CHECK(std::hypot(w.bodies().position[2].x(), w.bodies().position[2].y()) <= 0.375 + 1e-12);
}
