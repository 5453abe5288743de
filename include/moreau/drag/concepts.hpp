// SPDX-License-Identifier: MIT
// Contract of a drag model (DESIGN.md §2, STYLE.md §5.2). With `enabled == false` the
// whole drag pass is compiled out of the step. Models with drag arrive with issue #4.
//
// | Expression                                    | Semantics                                    |
// |-----------------------------------------------|----------------------------------------------|
// | `D::enabled`                                  | constexpr bool: is there a drag pass at all  |
// | `D::parameters`                               | runtime numbers (an aggregate, SI units)     |
// | `D::velocity_after(v, x, radius, density, dt, params)` | enabled only: v after Δt of drag alone [m/s] |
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
    };
}  // namespace detail

template <class D> concept DragModel = detail::declares_enabled<D> && (!D::enabled || detail::integrates_drag<D>);

}  // namespace moreau
