// SPDX-License-Identifier: MIT
// Newton-regime (quadratic) air drag on a sphere, MODEL.md eq. 2 and §3.2:
//   m dv/dt = −½ ρ_air C_d π r² ‖w‖ w,  w = v − u_fluid,  i.e. f = −(m/λ)‖w‖w with
//   λ = 2m/(ρ_air C_d π r²) = 8 ρ r/(3 ρ_air C_d)  (the bead's drag length).
// In still air the speed obeys ds/dt = −s²/λ, so one step of length Δt has the exact solution
//   w(t + Δt) = w(t) / (1 + Δt ‖w(t)‖/λ),
// used here (direction unchanged, unconditionally stable, MODEL.md §3.2 "semi-implicit");
// it makes a lone bead follow v(x) = v0 exp(−x/λ) and x(t) = λ ln(1 + v0 t/λ) (eq. 3).
#pragma once

#include <cmath>

#include <moreau/core/math.hpp>
#include <moreau/drag/concepts.hpp>
#include <moreau/drag/flow_fields.hpp>

namespace moreau::drag {

template <FlowField Flow = quiescent> struct basic_quadratic {
  static constexpr bool enabled = true;
  using flow_type = Flow;

  struct parameters {
    double air_density = 1.204;       ///< ρ_air [kg/m³] (20 °C, 1 atm); 0 switches the force off at run time
    double drag_coefficient = 0.44;   ///< C_d [-]: 0.44 subsonic sphere, ≈ 0.95 at Mach 1–3 (MODEL.md §3.3)
    half_space_region region{};       ///< where the air acts (default: everywhere)
  };

  /// 1/λ = ρ_air C_d π r² / (2 m) [1/m].
  [[nodiscard]] static double inverse_length(double radius, double mass, const parameters& p) noexcept {
    return p.air_density * p.drag_coefficient * math::pi<double> * radius * radius / (2.0 * mass);
  }

  [[nodiscard]] static vec3<double> velocity_after(const vec3<double>& v, const vec3<double>& x, double radius,
                                                   double mass, double dt, const parameters& p) noexcept {
    if (!p.region.contains(x)) return v;
    const vec3<double> u = Flow::velocity(x);
    const vec3<double> w = v - u;
    return u + w / (1.0 + dt * w.norm() * inverse_length(radius, mass, p));
  }

  [[nodiscard]] static vec3<double> force(const vec3<double>& v, const vec3<double>& x, double radius, double mass,
                                          const parameters& p) noexcept {
    if (!p.region.contains(x)) return vec3<double>::Zero();
    const vec3<double> w = v - Flow::velocity(x);
    return -mass * inverse_length(radius, mass, p) * w.norm() * w;
  }
};

using quadratic = basic_quadratic<>;
static_assert(DragModel<quadratic>);

}  // namespace moreau::drag
