// SPDX-License-Identifier: MIT
// Eigen aliases and the few small geometric kernels every folder needs: an orthonormal
// tangent basis for a contact normal and the exponential map of a rotation vector.
#pragma once

#include <cmath>
#include <concepts>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace moreau {

template <std::floating_point T> using vec3 = Eigen::Matrix<T, 3, 1>;
template <std::floating_point T> using mat3 = Eigen::Matrix<T, 3, 3>;
template <std::floating_point T> using quat = Eigen::Quaternion<T>;

namespace math {

template <std::floating_point T> inline constexpr T pi = T(3.141592653589793238462643383279502884L);

/// Unit vector t orthogonal to the unit vector n, continuous in n except where n ≈ ±e_x
/// switches branch. Built by crossing n with the axis it is least aligned with.
template <std::floating_point T>
[[nodiscard]] inline vec3<T> any_orthogonal_unit(const vec3<T>& n) noexcept {
  const vec3<T> axis = std::abs(n.x()) < T(0.57735) ? vec3<T>::UnitX()
                       : std::abs(n.y()) < T(0.57735) ? vec3<T>::UnitY()
                                                       : vec3<T>::UnitZ();
  return n.cross(axis).normalized();
}

/// Rotation by the rotation vector phi (axis · angle, rad): q = exp(phi/2) as a unit quaternion.
/// Uses the Taylor series of sin(x)/x near zero so tiny steps lose no digits.
template <std::floating_point T>
[[nodiscard]] inline quat<T> exp_map(const vec3<T>& phi) noexcept {
  const T angle = phi.norm();
  const T half = angle / 2;
  const T s = angle < T(1e-4) ? T(0.5) - angle * angle / T(48) : std::sin(half) / angle;
  return quat<T>(std::cos(half), s * phi.x(), s * phi.y(), s * phi.z());
}

template <std::floating_point T>
[[nodiscard]] inline bool all_finite(const vec3<T>& v) noexcept {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace math
}  // namespace moreau
