// SPDX-License-Identifier: MIT
// The runtime numbers of a world (SI units), for every shape set:
// one field per policy slot, declared in the slots' order so designated initializers read like
// the config (STYLE.md §5.3), plus the detection margins; and their validation.
#pragma once

#include <cmath>
#include <string_view>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

namespace moreau {

/// What a step does when its contact solver stops at its iteration cap (solver.max_checks)
/// without meeting the criterion.
enum class on_unconverged {
  continue_with_last_iterate,  ///< the step keeps the last impulses; step_report::solver and the run totals say so
  stop,                        ///< the step completes, then world::step throws moreau::error naming it
};

template <class Config> struct world_definition {
  using scalar = typename Config::scalar;
  vec3<scalar> gravity{scalar(0), scalar(0), scalar(-9.81)};          ///< body force per unit mass [m/s²]
  typename Config::contact_law::parameters contact_law{};             ///< defaults for unset material pairs
  typename Config::integrator::parameters integrator{};               ///< θ, step guard
  typename Config::solver::parameters solver{};                       ///< tolerance, sweeps (local solver)
  typename Config::drag::parameters drag{};                           ///< fluid (polyhedra: volume-equivalent radius)
  typename Config::broad_phase::parameters broad_phase{};             ///< grid over the bounding spheres
  /// Detection margin [m]. Contacts are detected when gap ≤ alert_distance +
  /// alert_fraction·r_min + 2(v_max + ‖g‖Δt)Δt, r_min the smallest radius (inscribed radius of a
  /// polyhedron), v_max the fastest surface point: the last term covers any closing within the
  /// step, the margins keep resting contacts persistent (warm start). Larger = more (open)
  /// contacts in the problem.
  double alert_distance = 0.0;
  double alert_fraction = 0.05;  ///< margin in units of r_min [-]
  on_unconverged unconverged = on_unconverged::continue_with_last_iterate;  ///< solver at its cap

  /// Throws moreau::error naming the first invalid number.
  void validate(std::string_view where) const {
    require(math::all_finite(gravity), where, "gravity must be finite", gravity);
    Config::contact_law::validate(contact_law, where);
    Config::integrator::validate(integrator, where);
    Config::solver::validate(solver, where);
    require(std::isfinite(alert_distance) && alert_distance >= 0.0, where, "alert_distance must be finite and >= 0",
            alert_distance);
    require(std::isfinite(alert_fraction) && alert_fraction >= 0.0, where, "alert_fraction must be finite and >= 0",
            alert_fraction);
  }
};

}  // namespace moreau
