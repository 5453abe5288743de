// SPDX-License-Identifier: MIT
// Contracts of drag models and of the fluid they see (DESIGN.md §2, STYLE.md §5.2). With
// `enabled == false` the drag pass is compiled out of the step.
//
// DragModel D:
// | Expression                                                   | Semantics                        |
// |--------------------------------------------------------------|----------------------------------|
// | `D::enabled`                                                 | constexpr bool: is there a drag pass |
// | `D::parameters`                                              | runtime numbers (aggregate, SI)  |
// | `D::velocity_after(v, x, radius, mass, dt, params)`          | enabled only: the body velocity after Δt of drag alone, from v at position x [m/s]; exact or unconditionally stable, never overshooting the fluid velocity |
// | `D::force(v, x, radius, mass, params)`                       | enabled only: the drag force at v [N] (for explicit integrators and reports) |
// FlowField F: `F::velocity(x)` [m/s]; the default `quiescent` is still air.
// All O(1), noexcept, finite for radius, mass > 0 and finite v.
#pragma once

#include <concepts>

#include <moreau/core/math.hpp>

namespace moreau {
namespace detail {
template <class D> concept declares_enabled = requires {
  { D::enabled } -> std::convertible_to<bool>;
  typename D::parameters;
};
template <class D> concept integrates_drag =
    requires(const vec3<double>& v, double r, const typename D::parameters& p) {
      { D::velocity_after(v, v, r, r, r, p) } -> std::convertible_to<vec3<double>>;
      { D::force(v, v, r, r, p) } -> std::convertible_to<vec3<double>>;
    };
}  // namespace detail

template <class D> concept DragModel = detail::declares_enabled<D> && (!D::enabled || detail::integrates_drag<D>);

template <class F> concept FlowField = requires(const vec3<double>& x) {
  { F::velocity(x) } -> std::convertible_to<vec3<double>>;
};

}  // namespace moreau
