// SPDX-License-Identifier: MIT
// Inner wall of a finite open tube: the points at distance `radius` from the axis line
// origin + s·axis, 0 ≤ s ≤ length. The free side is inside. For a centre x with axial
// coordinate s = (x − origin)·a and radial vector ρ = (x − origin) − s a:
//   d(x) = radius − ‖ρ‖,   n(x) = −ρ/‖ρ‖ (towards the axis),
// and d = +inf outside 0 ≤ s ≤ length: beyond its ends the tube cannot be touched, so a
// bead leaving the canon is free at once (MODEL.md §2.4). A centre outside the tube (‖ρ‖ > R)
// is free too: only the inner face is modelled, and a bead that spread past the exit and
// comes back beside the tube must not be pulled through the wall.
#pragma once

#include <concepts>
#include <limits>
#include <string_view>

#include <moreau/boundaries/concepts.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

namespace moreau::boundaries {

template <std::floating_point T> struct cylinder {
  using scalar_type = T;
  vec3<T> origin = vec3<T>::Zero();  ///< point of the axis where the tube starts [m]
  vec3<T> axis = vec3<T>::UnitZ();   ///< direction of the axis; normalised by the world [-]
  T radius = T(0);                   ///< inner radius R > 0 [m]
  T length = T(0);                   ///< extent along the axis from origin, > 0 [m]

  [[nodiscard]] T axial_coordinate(const vec3<T>& x) const noexcept { return (x - origin).dot(axis); }
  [[nodiscard]] bool within_extent(const vec3<T>& x) const noexcept {
    const T s = axial_coordinate(x);
    return s >= T(0) && s <= length;
  }
  [[nodiscard]] T radial_distance(const vec3<T>& x) const noexcept {
    const vec3<T> d = x - origin;
    return (d - d.dot(axis) * axis).norm();
  }
  [[nodiscard]] T signed_distance(const vec3<T>& x) const noexcept {
    if (!within_extent(x)) return std::numeric_limits<T>::infinity();
    const T rho = radial_distance(x);
    return rho > radius ? std::numeric_limits<T>::infinity() : radius - rho;
  }
  /// Towards the axis. On the axis itself every radial direction is as good: one is chosen.
  [[nodiscard]] vec3<T> normal_at(const vec3<T>& x) const noexcept {
    const vec3<T> d = x - origin;
    const vec3<T> rho = d - d.dot(axis) * axis;
    const T norm = rho.norm();
    if (norm > T(0)) return -rho / norm;
    return math::any_orthogonal_unit(axis);
  }

  void validate(std::string_view where) const {
    require(math::all_finite(origin), where, "cylinder origin must be finite", origin);
    require(math::all_finite(axis) && axis.norm() > T(0), where, "cylinder axis must be finite and non-zero", axis);
    require_positive(radius, where, "cylinder radius");
    require_positive(length, where, "cylinder length");
  }
  [[nodiscard]] cylinder normalized() const { return {origin, axis.normalized(), radius, length}; }
};

}  // namespace moreau::boundaries

static_assert(moreau::Boundary<moreau::boundaries::cylinder<double>>);
