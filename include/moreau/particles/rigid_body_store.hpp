// SPDX-License-Identifier: MIT
// Struct-of-arrays storage of the bodies of a shape set that holds convex polyhedra (with or
// without spheres): full principal inertia, the shape type and index of each body, and the
// bounding and inscribed radii the broad phase and the step guard read. The world picks it
// instead of body_store when the shape set says so at compile time (scene/world.hpp). Removal
// compacts the arrays in order and returns each old slot's new one, as body_store does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <moreau/core/config.hpp>
#include <moreau/core/math.hpp>
#include <moreau/particles/body_store.hpp>

namespace moreau {

template <std::floating_point T> struct rigid_body_store {
  using scalar = T;
  static constexpr bool has_rotation = true;

  std::vector<vec3<T>> position;           ///< centroid [m]
  std::vector<quat<T>> orientation;        ///< body (principal axes) → world [-]
  std::vector<vec3<T>> velocity;           ///< [m/s]
  std::vector<vec3<T>> angular_velocity;   ///< world frame [rad/s]
  std::vector<T> inverse_mass;             ///< [1/kg]
  std::vector<vec3<T>> principal_inertia;  ///< I₁, I₂, I₃ about the body axes [kg m²]
  std::vector<std::uint32_t> material;     ///< index into the world's material table
  std::vector<std::uint64_t> id;           ///< stable identity, never reused
  std::vector<std::uint8_t> shape_type;    ///< index of the body's shape type in the shape set
  std::vector<std::uint32_t> shape_index;  ///< index among the shapes of that type
  std::vector<T> bounding_radius;          ///< [m]
  std::vector<T> inscribed_radius;         ///< sphere radius, or the centroid's distance to the nearest face [m]

  [[nodiscard]] std::size_t size() const noexcept { return position.size(); }
  [[nodiscard]] bool empty() const noexcept { return position.empty(); }

  /// Removes every body for which keep(slot) is false, preserving the order of the others.
  /// new_slot[old] is the body's new slot, or removed_slot; O(N).
  template <class Keep> std::size_t compact(Keep&& keep, std::vector<std::uint32_t>& new_slot) {
    const std::size_t n = size();
    new_slot.assign(n, removed_slot);
    std::uint32_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (keep(i)) new_slot[i] = kept++;
    if (kept == n) return 0;
    for_each_array([&](auto& v) {
      for (std::size_t i = 0; i < n; ++i)
        if (new_slot[i] != removed_slot) v[new_slot[i]] = v[i];
      v.resize(kept);
    });
    return n - kept;
  }

 private:
  template <class F> void for_each_array(F&& f) {
    f(position);
    f(orientation);
    f(velocity);
    f(angular_velocity);
    f(inverse_mass);
    f(principal_inertia);
    f(material);
    f(id);
    f(shape_type);
    f(shape_index);
    f(bounding_radius);
    f(inscribed_radius);
  }
};

}  // namespace moreau
