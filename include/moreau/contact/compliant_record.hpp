// SPDX-License-Identifier: MIT
// One contact of a compliant (penalty) law in the current configuration: geometry, the
// force it exerts on body a (−force on b) and its tangential history ξ.
#pragma once

#include <cstdint>

#include <moreau/core/math.hpp>

namespace moreau::contact {

template <std::floating_point T> struct compliant_record {
  static constexpr bool has_tangent = true;
  using impulse_type = vec3<T>;
  std::uint32_t a;                   ///< body slot of a
  std::uint32_t b;                   ///< body slot of b (the static sentinel slot for a wall)
  vec3<T> normal;                    ///< from b to a
  T lever_a;                         ///< [m]
  T lever_b;                         ///< [m], 0 for a wall
  vec3<T> force;                     ///< force on a, world frame [N]
  vec3<double> tangential_history;   ///< ξ, elastic tangential displacement [m]
};

}  // namespace moreau::contact
