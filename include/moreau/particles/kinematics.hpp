// SPDX-License-Identifier: MIT
// Kinematics policies: rigid bodies (6 DOF) or translation only (3 DOF, no spin storage).
#pragma once

#include <moreau/particles/concepts.hpp>

namespace moreau {

/// Translation and rotation; orientations integrated by the exponential map.
struct rigid_body {
  static constexpr bool has_rotation = true;
};

/// Translation only: no orientation or angular-velocity arrays, no rotational terms in W.
struct translation_only {
  static constexpr bool has_rotation = false;
};

static_assert(Kinematics<rigid_body> && Kinematics<translation_only>);

}  // namespace moreau
