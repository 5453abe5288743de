// SPDX-License-Identifier: MIT
// Fluid velocity fields seen by the drag models. `quiescent`: still air, u = 0 everywhere.
#pragma once

#include <moreau/core/math.hpp>
#include <moreau/drag/concepts.hpp>

namespace moreau::drag {

struct quiescent {
  static vec3<double> velocity(const vec3<double>&) noexcept { return vec3<double>::Zero(); }
};
static_assert(FlowField<quiescent>);

/// Where a drag model acts: the half-space (x − point)·normal ≥ 0; normal = 0 means everywhere.
/// For the jet: the air past the canon exit plane.
struct half_space_region {
  vec3<double> point = vec3<double>::Zero();   ///< a point of the bounding plane [m]
  vec3<double> normal = vec3<double>::Zero();  ///< towards the region; zero = no bound [-]
  [[nodiscard]] bool contains(const vec3<double>& x) const noexcept { return (x - point).dot(normal) >= 0.0; }
};

}  // namespace moreau::drag
