// SPDX-License-Identifier: MIT
// Exact narrow phase of spheres against spheres and fixed walls, with an alert distance.
// Convention: the normal n points from body b to body a (from the wall into the free side),
// gap g = distance between surfaces along n (< 0 when they overlap). The contact point lies
// halfway across the gap, at lever distance ℓ_a = r_a + g/2 behind a's centre along −n and
// ℓ_b = r_b + g/2 in front of b's centre, so both bodies see the same point and a contact
// impulse conserves angular momentum exactly (tests/physics/nscd/momentum.cpp).
#pragma once

#include <cmath>
#include <concepts>
#include <optional>

#include <moreau/boundaries/concepts.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

template <std::floating_point T> struct contact_geometry {
  vec3<T> normal;  ///< unit, from b to a [-]
  T gap;           ///< surface separation along the normal [m]
  T lever_a;       ///< distance from a's centre to the contact point [m]
  T lever_b;       ///< same for b (0 for a wall) [m]
};

template <std::floating_point T>
[[nodiscard]] inline std::optional<contact_geometry<T>> collide_spheres(const vec3<T>& xa, T ra, const vec3<T>& xb,
                                                                       T rb, T alert) noexcept {
  const vec3<T> d = xa - xb;
  const T reach = ra + rb + alert;
  const T dist2 = d.squaredNorm();
  if (dist2 > reach * reach) return std::nullopt;
  const T dist = std::sqrt(dist2);
  const T gap = dist - ra - rb;
  // Coincident centres: any direction separates them; +z is chosen, deterministic.
  const vec3<T> n = dist > T(0) ? vec3<T>(d / dist) : vec3<T>::UnitZ();
  return contact_geometry<T>{n, gap, ra + gap / 2, rb + gap / 2};
}

template <std::floating_point T, Boundary B>
[[nodiscard]] inline std::optional<contact_geometry<T>> collide_sphere_wall(const vec3<T>& x, T r, const B& wall,
                                                                           T alert) noexcept {
  const T gap = T(wall.signed_distance(x)) - r;
  if (!(gap <= alert)) return std::nullopt;
  return contact_geometry<T>{wall.normal_at(x), gap, r + gap / 2, T(0)};
}

}  // namespace moreau::contact
