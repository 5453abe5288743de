// SPDX-License-Identifier: MIT
// Small helpers shared by the NSCD physics tests.
#pragma once

#include <cmath>

#include <moreau/moreau.hpp>
#include <moreau/solvers/automatic.hpp>

namespace moreau::test {

/// Frictionless, no rotation: the smallest configuration.
struct frictionless_config : defaults<double> {
  using contact_law = contact::frictionless;
  using kinematics = translation_only;
};

/// Frictional without rotation (a sliding block), by explicit opt-in.
struct sliding_block_config : defaults<double> {
  using kinematics = translation_only;
  static constexpr bool allow_sliding_without_rolling = true;
};

/// NLGS alone (the default, named): for tests of Gauss–Seidel's own behaviour.
struct nlgs_config : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<>;
};

/// NLGS, then semi-smooth Newton and ADMM on the stored W when it stalls.
struct automatic_config : defaults<double> {
  using solver = solvers::automatic<>;
};

/// Fixed contact order, so small analytic cases are deterministic in the obvious way.
struct fixed_order_config : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<solvers::criteria::qm16, solvers::order::fixed>;
};

/// Contacts grouped by colour (solvers/contact_colouring.hpp), the order a parallel sweep needs.
struct coloured_config : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<solvers::criteria::qm16, solvers::order::coloured>;
};

inline constexpr double g = 9.81;

template <class W> double total_mass(const W& w) {
  double m = 0;
  for (double im : w.bodies().inverse_mass) m += 1.0 / im;
  return m;
}

template <class W> vec3<double> linear_momentum(const W& w) {
  vec3<double> p = vec3<double>::Zero();
  for (std::size_t i = 0; i < w.body_count(); ++i) p += w.bodies().velocity[i] / w.bodies().inverse_mass[i];
  return p;
}

/// L = Σ m x × v + I ω about the origin.
template <class W> vec3<double> angular_momentum(const W& w) {
  vec3<double> l = vec3<double>::Zero();
  const auto& b = w.bodies();
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    l += b.position[i].cross(b.velocity[i]) / b.inverse_mass[i];
    if constexpr (W::has_rotation) l += b.angular_velocity[i] / b.inverse_inertia[i];
  }
  return l;
}

}  // namespace moreau::test
