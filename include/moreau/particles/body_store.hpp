// SPDX-License-Identifier: MIT
// Struct-of-arrays storage of the bodies of one shape type. Arrays that the kinematics policy
// does not need (orientation, angular velocity, inverse inertia) are empty absent<> members.
// Removal keeps the arrays dense by compaction, and a reordering permutes them; both return
// the old→new slot map, so that the world can renumber the contacts it keeps for warm start
// (DESIGN.md §4).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <moreau/core/absent.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/math.hpp>
#include <moreau/particles/concepts.hpp>
#include <moreau/shapes/concepts.hpp>

namespace moreau {

namespace detail {
struct orientation_tag {};
struct angular_velocity_tag {};
struct inverse_inertia_tag {};
}  // namespace detail

/// Slot value for a body that a removal deleted.
inline constexpr std::uint32_t removed_slot = std::numeric_limits<std::uint32_t>::max();

template <Shape S, Kinematics K> struct body_store {
  using shape_type = S;
  using scalar = typename S::scalar_type;
  static constexpr bool has_rotation = K::has_rotation;

  std::vector<S> shape;                 ///< per-body geometry (for spheres: the radius)
  std::vector<vec3<scalar>> position;   ///< centre of mass [m]
  std::vector<vec3<scalar>> velocity;   ///< centre-of-mass velocity [m/s]
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_rotation, std::vector<quat<scalar>>, detail::orientation_tag>
      orientation;  ///< body-to-world rotation (unit quaternion)
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_rotation, std::vector<vec3<scalar>>, detail::angular_velocity_tag>
      angular_velocity;  ///< world frame [rad/s]
  std::vector<scalar> inverse_mass;     ///< 1/m [1/kg]
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_rotation, std::vector<scalar>, detail::inverse_inertia_tag>
      inverse_inertia;  ///< 1/I of an isotropic body [1/(kg m²)]
  std::vector<std::uint32_t> material;  ///< index into the world's material table
  std::vector<std::uint64_t> id;        ///< stable identity, never reused

  [[nodiscard]] std::size_t size() const noexcept { return position.size(); }
  [[nodiscard]] bool empty() const noexcept { return position.empty(); }

  void reserve(std::size_t n) {
    shape.reserve(n);
    position.reserve(n);
    velocity.reserve(n);
    inverse_mass.reserve(n);
    material.reserve(n);
    id.reserve(n);
    if constexpr (has_rotation) {
      orientation.reserve(n);
      angular_velocity.reserve(n);
      inverse_inertia.reserve(n);
    }
  }

  /// Appends one body; mass properties are the caller's (the world computes them).
  std::uint32_t push_back(const S& s, const vec3<scalar>& x, const quat<scalar>& orientation_0, const vec3<scalar>& v,
                          const vec3<scalar>& omega, scalar mass, scalar inertia, std::uint32_t material_index,
                          std::uint64_t identity) {
    shape.push_back(s);
    position.push_back(x);
    velocity.push_back(v);
    inverse_mass.push_back(scalar(1) / mass);
    material.push_back(material_index);
    id.push_back(identity);
    if constexpr (has_rotation) {
      orientation.push_back(orientation_0);
      angular_velocity.push_back(omega);
      inverse_inertia.push_back(scalar(1) / inertia);
    }
    return static_cast<std::uint32_t>(size() - 1);
  }

  /// Removes every body for which keep(slot) is false, preserving the order of the others.
  /// Writes old slot → new slot (or removed_slot) into `new_slot`; O(N).
  template <class Keep> std::size_t compact(Keep&& keep, std::vector<std::uint32_t>& new_slot) {
    const std::size_t n = size();
    new_slot.assign(n, removed_slot);
    std::size_t w = 0;
    for (std::size_t r = 0; r < n; ++r) {
      if (!keep(r)) continue;
      new_slot[r] = static_cast<std::uint32_t>(w);
      if (w != r) move_slot(r, w);
      ++w;
    }
    resize(w);
    return n - w;
  }

  /// Reorders the bodies: new slot k holds the body of old slot order[k], `order` a
  /// permutation of 0..N−1. Writes old slot → new slot into `new_slot`; O(N).
  void permute(std::span<const std::uint32_t> order, std::vector<std::uint32_t>& new_slot) {
    const std::size_t n = size();
    new_slot.assign(n, removed_slot);
    for (std::size_t k = 0; k < n; ++k) new_slot[order[k]] = static_cast<std::uint32_t>(k);
    auto gather = [&](auto& array) {
      auto reordered = array;
      for (std::size_t k = 0; k < n; ++k) reordered[k] = array[order[k]];
      array.swap(reordered);
    };
    gather(shape);
    gather(position);
    gather(velocity);
    gather(inverse_mass);
    gather(material);
    gather(id);
    if constexpr (has_rotation) {
      gather(orientation);
      gather(angular_velocity);
      gather(inverse_inertia);
    }
  }

 private:
  void move_slot(std::size_t from, std::size_t to) {
    shape[to] = shape[from];
    position[to] = position[from];
    velocity[to] = velocity[from];
    inverse_mass[to] = inverse_mass[from];
    material[to] = material[from];
    id[to] = id[from];
    if constexpr (has_rotation) {
      orientation[to] = orientation[from];
      angular_velocity[to] = angular_velocity[from];
      inverse_inertia[to] = inverse_inertia[from];
    }
  }
  void resize(std::size_t n) {
    shape.resize(n);
    position.resize(n);
    velocity.resize(n);
    inverse_mass.resize(n);
    material.resize(n);
    id.resize(n);
    if constexpr (has_rotation) {
      orientation.resize(n);
      angular_velocity.resize(n);
      inverse_inertia.resize(n);
    }
  }
};

}  // namespace moreau
