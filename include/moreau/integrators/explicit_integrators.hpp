// SPDX-License-Identifier: MIT
// Explicit integrators for compliant (penalty) contact laws. Each drives one step through
// three stages the world provides: compute_forces() (detection + contact, gravity and drag
// forces at the current state), kick(h) (v += h F/m, ω += h τ/I) and drift(h) (q += h v,
// R = exp(hω)R). Both are symplectic for conservative forces; stability needs Δt below the
// critical step 2/ω_max of the stiffest contact, which the world reports every step and,
// by the integrator's choice, refuses to exceed or only flags (then an energy monitor stops
// a blow-up with a clear error before NaN appears).
//   symplectic_euler:  F(q_n, v_n); v_{n+1} = v_n + Δt F/m; q_{n+1} = q_n + Δt v_{n+1}   (1st order)
//   velocity_verlet:   v_{n+½} = v_n + Δt/2 F_n/m; q_{n+1} = q_n + Δt v_{n+½};
//                      F_{n+1} = F(q_{n+1}, v_{n+½}); v_{n+1} = v_{n+½} + Δt/2 F_{n+1}/m   (2nd order)
#pragma once

#include <string_view>

#include <moreau/core/error.hpp>
#include <moreau/integrators/concepts.hpp>

namespace moreau::integrators {

enum class on_critical_step { refuse, warn };

struct explicit_parameters {
  /// What a step with Δt above the critical step does: refuse (throw moreau::error) or go on,
  /// flagged in the report and watched by the energy monitor.
  on_critical_step above_critical = on_critical_step::refuse;
  /// Fraction of the critical step that is accepted, ∈ (0, 1] [-]
  double critical_fraction = 1.0;
  /// Step guard as for moreau_jean: max ‖v‖Δt ≤ this fraction of the smallest radius [-]
  double max_displacement_ratio = 0.5;
};

inline void validate_explicit(const explicit_parameters& p, std::string_view where) {
  require(p.critical_fraction > 0.0 && p.critical_fraction <= 1.0, where, "critical_fraction must lie in (0, 1]",
          p.critical_fraction);
  require_positive(p.max_displacement_ratio, where, "max_displacement_ratio");
}

struct symplectic_euler {
  static constexpr integrator_category category = integrator_category::explicit_force;
  using parameters = explicit_parameters;
  static void validate(const parameters& p, std::string_view where) { validate_explicit(p, where); }
  template <class Stages, class T> static void step(Stages& s, T dt) {
    s.compute_forces();
    s.kick(dt);
    s.drift(dt);
  }
};

struct velocity_verlet {
  static constexpr integrator_category category = integrator_category::explicit_force;
  using parameters = explicit_parameters;
  static void validate(const parameters& p, std::string_view where) { validate_explicit(p, where); }
  template <class Stages, class T> static void step(Stages& s, T dt) {
    if (!s.forces_valid()) s.compute_forces();
    s.kick(dt / 2);
    s.drift(dt);
    s.compute_forces();
    s.kick(dt / 2);
  }
};

static_assert(Integrator<symplectic_euler> && Integrator<velocity_verlet>);

}  // namespace moreau::integrators
