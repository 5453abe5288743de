// SPDX-License-Identifier: MIT
// Contract of a particle shape (DESIGN.md §2, STYLE.md §5.2).
//
// | Associated / expression      | Type          | Semantics                                          |
// |------------------------------|---------------|----------------------------------------------------|
// | `S::scalar_type`             | floating type | the scalar of lengths                              |
// | `s.bounding_radius()`        | scalar        | radius of the smallest centred ball holding s [m]  |
// | `s.volume()`                 | scalar        | volume [m³]                                        |
// | `s.unit_inertia()`           | mat3          | inertia about the centre per unit mass [m²], body frame |
// | `s.support(d)`               | vec3          | farthest point of s along d, body frame [m]        |
// | `is_isotropic_v<S>`          | bool          | orientation never changes the geometry (spheres)   |
// All O(1) for spheres; noexcept; finite for a valid shape.
#pragma once

#include <concepts>
#include <type_traits>

#include <moreau/core/math.hpp>

namespace moreau {

/// Customization point: specialise to true for shapes whose geometry ignores orientation.
template <class S> inline constexpr bool is_isotropic_v = false;

namespace detail {
template <class S> concept has_scalar_type = std::floating_point<typename S::scalar_type>;
template <class S> concept has_bounding_radius = requires(const S& s) {
  { s.bounding_radius() } -> std::convertible_to<typename S::scalar_type>;
};
template <class S> concept has_mass_properties = requires(const S& s) {
  { s.volume() } -> std::convertible_to<typename S::scalar_type>;
  { s.unit_inertia() } -> std::convertible_to<mat3<typename S::scalar_type>>;
};
template <class S> concept has_support_map = requires(const S& s, const vec3<typename S::scalar_type>& d) {
  { s.support(d) } -> std::convertible_to<vec3<typename S::scalar_type>>;
};
}  // namespace detail

/// A convex rigid particle shape in its body frame.
template <class S>
concept Shape = detail::has_scalar_type<S> && detail::has_bounding_radius<S> && detail::has_mass_properties<S> &&
                detail::has_support_map<S>;

}  // namespace moreau
