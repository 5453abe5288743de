// SPDX-License-Identifier: MIT
// The default policy bundle. A configuration inherits it and overrides only what differs
// (STYLE.md §6 lesson 1):
//   struct my_scene : moreau::defaults<double> { using contact_law = moreau::contact::frictionless; };
#pragma once

#include <concepts>

#include <moreau/contact/detection/uniform_grid.hpp>
#include <moreau/contact/laws/signorini_coulomb.hpp>
#include <moreau/core/type_list.hpp>
#include <moreau/drag/none.hpp>
#include <moreau/integrators/moreau_jean.hpp>
#include <moreau/particles/kinematics.hpp>
#include <moreau/shapes/sphere.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

namespace moreau {

template <std::floating_point T> struct defaults {
  using scalar = T;                                              ///< scalar of the state
  using shapes = shape_set<moreau::shapes::sphere<T>>;           ///< particle shapes present
  using kinematics = rigid_body;                                 ///< friction makes spheres spin
  using contact_law = contact::signorini_coulomb;                ///< Signorini + Coulomb (IQS by default)
  using solver = solvers::nonlinear_gauss_seidel<>;              ///< QM/16, shuffled order
  using integrator = integrators::moreau_jean;                   ///< θ-method, event capturing
  using drag = moreau::drag::none;                               ///< no fluid
  using broad_phase = contact::uniform_grid;                     ///< hashed cell grid
  /// Friction with translation_only is refused unless this is true (no rolling then).
  static constexpr bool allow_sliding_without_rolling = false;
};

}  // namespace moreau
