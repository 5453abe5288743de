// SPDX-License-Identifier: MIT
// Solid sphere: V = 4/3 π r³, I = 2/5 m r² about any centre axis (so W_tt = 3.5 W_nn for a
// contact between solid spheres, MODEL.md §4.2). Models Shape; isotropic.
#pragma once

#include <concepts>

#include <moreau/core/math.hpp>
#include <moreau/shapes/concepts.hpp>

namespace moreau::shapes {

template <std::floating_point T> struct sphere {
  using scalar_type = T;
  T radius = T(0);  ///< radius r > 0 [m]

  [[nodiscard]] constexpr T bounding_radius() const noexcept { return radius; }
  [[nodiscard]] constexpr T volume() const noexcept { return T(4) / T(3) * math::pi<T> * radius * radius * radius; }
  /// Isotropic inertia per unit mass, 2/5 r² [m²].
  [[nodiscard]] constexpr T unit_inertia_scalar() const noexcept { return T(0.4) * radius * radius; }
  [[nodiscard]] mat3<T> unit_inertia() const noexcept { return mat3<T>::Identity() * unit_inertia_scalar(); }
  [[nodiscard]] vec3<T> support(const vec3<T>& direction) const noexcept {
    const T norm = direction.norm();
    return norm > T(0) ? vec3<T>(direction * (radius / norm)) : vec3<T>(radius, T(0), T(0));
  }
};

}  // namespace moreau::shapes

namespace moreau {
template <class T> inline constexpr bool is_isotropic_v<shapes::sphere<T>> = true;
static_assert(Shape<shapes::sphere<double>>);
static_assert(Shape<shapes::sphere<float>>);
}  // namespace moreau
