// SPDX-License-Identifier: MIT
// Stokes (linear) drag for slow flows, Re ≪ 1: f = −3π μ_f d (v − u) = −(m/τ)(v − u), with the
// particle relaxation time τ = m/(6π μ_f r). One step has the exact solution
//   v(t + Δt) = u + (v(t) − u) exp(−Δt/τ),
// so the update never overshoots the fluid velocity whatever Δt.
#pragma once

#include <cmath>

#include <moreau/core/math.hpp>
#include <moreau/drag/concepts.hpp>
#include <moreau/drag/flow_fields.hpp>

namespace moreau::drag {

template <FlowField Flow = quiescent> struct basic_stokes {
  static constexpr bool enabled = true;
  using flow_type = Flow;

  struct parameters {
    double dynamic_viscosity = 1.81e-5;  ///< μ_f [Pa s] (air at 20 °C; water 1.0e-3)
    half_space_region region{};          ///< where the fluid acts (default: everywhere)
  };

  /// 1/τ = 6π μ_f r/m [1/s].
  [[nodiscard]] static double inverse_relaxation_time(double radius, double mass, const parameters& p) noexcept {
    return 6.0 * math::pi<double> * p.dynamic_viscosity * radius / mass;
  }

  [[nodiscard]] static vec3<double> velocity_after(const vec3<double>& v, const vec3<double>& x, double radius,
                                                   double mass, double dt, const parameters& p) noexcept {
    if (!p.region.contains(x)) return v;
    const vec3<double> u = Flow::velocity(x);
    return u + (v - u) * std::exp(-dt * inverse_relaxation_time(radius, mass, p));
  }

  [[nodiscard]] static vec3<double> force(const vec3<double>& v, const vec3<double>& x, double radius, double mass,
                                          const parameters& p) noexcept {
    if (!p.region.contains(x)) return vec3<double>::Zero();
    return -mass * inverse_relaxation_time(radius, mass, p) * (v - Flow::velocity(x));
  }
};

using stokes = basic_stokes<>;
static_assert(DragModel<stokes>);

}  // namespace moreau::drag
