// SPDX-License-Identifier: MIT
// Contract of a fixed wall (DESIGN.md §2). A boundary is a static obstacle described by the
// signed distance of a point to its surface, measured on the free side, and the unit normal
// pointing into the free side. Sphere–wall contact follows: gap = signed_distance(x) − r.
//
// | Expression            | Type   | Semantics                                                      |
// |-----------------------|--------|----------------------------------------------------------------|
// | `B::scalar_type`      | float  | scalar of lengths                                              |
// | `b.signed_distance(x)`| scalar | distance from x to the surface, > 0 on the free side [m]; +inf where the wall cannot be touched (outside a tube's extent) |
// | `b.normal_at(x)`      | vec3   | unit normal at the point of the surface closest to x, into the free side |
// | `b.validate(where)`   | void   | throws moreau::error naming the bad field                      |
// All O(1), pure.
#pragma once

#include <concepts>
#include <string_view>

#include <moreau/core/math.hpp>

namespace moreau {
namespace detail {
template <class B> concept has_signed_distance = requires(const B& b, const vec3<typename B::scalar_type>& x) {
  { b.signed_distance(x) } -> std::convertible_to<typename B::scalar_type>;
  { b.normal_at(x) } -> std::convertible_to<vec3<typename B::scalar_type>>;
};
template <class B> concept validates_itself = requires(const B& b, std::string_view where) { b.validate(where); };
}  // namespace detail

template <class B>
concept Boundary = std::floating_point<typename B::scalar_type> && detail::has_signed_distance<B> &&
                   detail::validates_itself<B>;

}  // namespace moreau
