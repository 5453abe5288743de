// SPDX-License-Identifier: MIT
// Contract of a kinematics policy: whether bodies carry an orientation and an angular
// velocity at all. Without rotation those arrays do not exist (STYLE.md §5.4 rule 2).
//
// | Expression          | Type           | Semantics                                     |
// |---------------------|----------------|-----------------------------------------------|
// | `K::has_rotation`   | constexpr bool | orientation + angular velocity are integrated |
#pragma once

#include <concepts>

namespace moreau {
namespace detail {
template <class K> concept declares_has_rotation = requires {
  { K::has_rotation } -> std::convertible_to<bool>;
};
}  // namespace detail

template <class K> concept Kinematics = detail::declares_has_rotation<K>;

}  // namespace moreau
