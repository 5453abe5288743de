// SPDX-License-Identifier: MIT
// Half-space wall {x : (x − point)·normal ≥ 0 is free}, any orientation.
// signed distance d(x) = (x − point)·n with n = normal/‖normal‖.
#pragma once

#include <concepts>
#include <string_view>

#include <moreau/boundaries/concepts.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

namespace moreau::boundaries {

template <std::floating_point T> struct plane {
  using scalar_type = T;
  vec3<T> point = vec3<T>::Zero();   ///< any point of the wall surface [m]
  vec3<T> normal = vec3<T>::UnitZ(); ///< direction into the free side; normalised by the world [-]

  [[nodiscard]] T signed_distance(const vec3<T>& x) const noexcept { return (x - point).dot(normal); }
  [[nodiscard]] vec3<T> normal_at(const vec3<T>&) const noexcept { return normal; }

  void validate(std::string_view where) const {
    require(math::all_finite(point), where, "plane point must be finite", point);
    require(math::all_finite(normal) && normal.norm() > T(0), where, "plane normal must be finite and non-zero",
            normal);
  }
  /// The same wall with a unit normal.
  [[nodiscard]] plane normalized() const { return {point, normal.normalized()}; }
};

}  // namespace moreau::boundaries

static_assert(moreau::Boundary<moreau::boundaries::plane<double>>);
