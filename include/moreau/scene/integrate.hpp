// SPDX-License-Identifier: MIT
// Odeint-style driver: advance a world with a constant step to t_end, calling observers.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <utility>

#include <moreau/core/error.hpp>
#include <moreau/report/run_report.hpp>
#include <moreau/report/step_report.hpp>
#include <moreau/scene/observers.hpp>

namespace moreau {

/// Steps `world` from its current time to t_end [s] with step dt [s] (the number of steps is
/// rounded to the nearest integer), calling each observer after every step.
template <class World, class... Observers>
run_totals integrate(World& world, double dt, double t_end, Observers&&... observers) {
  require_positive(dt, "moreau::integrate", "dt");
  require(std::isfinite(t_end), "moreau::integrate", "t_end must be finite", t_end);
  const double span = t_end - world.time();
  const auto steps = span > 0 ? static_cast<std::uint64_t>(std::llround(span / dt)) : 0u;
  run_totals totals;
  totals.energy_start = world.kinetic_energy() + world.potential_energy();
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
  totals.energy_end = world.kinetic_energy() + world.potential_energy();
  return totals;
}

}  // namespace moreau
