// SPDX-License-Identifier: MIT
// Odeint-style driver: advance a world with a constant step to t_end, calling observers.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <utility>

#include <moreau/core/error.hpp>
#include <moreau/report/step_report.hpp>
#include <moreau/scene/observers.hpp>

namespace moreau {

/// Totals over a run: the sum of the step reports' costs and the worst accuracy seen.
struct run_totals {
  std::uint64_t steps = 0;
  std::uint64_t iterations = 0;
  std::uint64_t unconverged_steps = 0;
  double max_solver_error = 0;
  double max_interpenetration = 0;
  double detection_seconds = 0, free_velocity_seconds = 0, solve_seconds = 0, update_seconds = 0,
         observer_seconds = 0, check_seconds = 0;

  void add(const step_report& r) {
    ++steps;
    iterations += std::uint64_t(r.solver.iterations);
    if (!r.solver.converged) ++unconverged_steps;
    max_solver_error = std::max(max_solver_error, r.solver.error);
    max_interpenetration = std::max(max_interpenetration, r.max_interpenetration);
    detection_seconds += r.detection_seconds;
    free_velocity_seconds += r.free_velocity_seconds;
    solve_seconds += r.solve_seconds;
    update_seconds += r.update_seconds;
    observer_seconds += r.observer_seconds;
    check_seconds += r.solver.check_seconds;
  }
};

/// Steps `world` from its current time to t_end [s] with step dt [s] (the number of steps is
/// rounded to the nearest integer), calling each observer after every step.
template <class World, class... Observers>
run_totals integrate(World& world, double dt, double t_end, Observers&&... observers) {
  require_positive(dt, "moreau::integrate", "dt");
  require(std::isfinite(t_end), "moreau::integrate", "t_end must be finite", t_end);
  const double span = t_end - world.time();
  const auto steps = span > 0 ? static_cast<std::uint64_t>(std::llround(span / dt)) : 0u;
  run_totals totals;
  for (std::uint64_t k = 0; k < steps; ++k) {
    if constexpr (sizeof...(Observers) == 0) {
      totals.add(world.step(typename World::scalar(dt)));
    } else {
      step_report r = world.step(typename World::scalar(dt));
      const auto t0 = std::chrono::steady_clock::now();
      (observers(std::as_const(world), std::as_const(r)), ...);
      r.observer_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      totals.add(r);
    }
  }
  return totals;
}

}  // namespace moreau
