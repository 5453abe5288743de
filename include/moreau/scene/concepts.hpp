// SPDX-License-Identifier: MIT
// Checks of a whole configuration: one static_assert sentence per slot, then the
// cross-policy rules (STYLE.md §5.2, §5.5). Messages: "moreau::world: <what>; <how to fix>".
// Each sentence is pinned by a test in tests/fail/.
#pragma once

#include <concepts>

#include <moreau/boundaries/concepts.hpp>
#include <moreau/contact/detection/concepts.hpp>
#include <moreau/contact/laws/concepts.hpp>
#include <moreau/core/type_list.hpp>
#include <moreau/drag/concepts.hpp>
#include <moreau/integrators/concepts.hpp>
#include <moreau/particles/concepts.hpp>
#include <moreau/shapes/concepts.hpp>
#include <moreau/shapes/sphere.hpp>
#include <moreau/solvers/concepts.hpp>

namespace moreau::detail {

template <class List> struct all_shapes;
template <class... S> struct all_shapes<shape_set<S...>> : std::bool_constant<(Shape<S> && ...)> {};
template <class List> struct all_isotropic;
template <class... S> struct all_isotropic<shape_set<S...>> : std::bool_constant<(is_isotropic_v<S> && ...)> {};

template <class C> consteval bool check_config() {
  static_assert(std::floating_point<typename C::scalar>,
                "moreau::world: Config::scalar must be a floating-point type; inherit moreau::defaults<double>");
  static_assert(is_shape_set_v<typename C::shapes>,
                "moreau::world: Config::shapes must be a moreau::shape_set<...> of particle shapes");
  static_assert(all_shapes<typename C::shapes>::value,
                "moreau::world: every type in Config::shapes must model moreau::Shape (scalar_type, "
                "bounding_radius(), volume(), unit_inertia(), support(dir)); see <moreau/shapes/concepts.hpp>");
  static_assert(Kinematics<typename C::kinematics>,
                "moreau::world: Config::kinematics must model moreau::Kinematics; use moreau::rigid_body or "
                "moreau::translation_only");
  static_assert(ContactLaw<typename C::contact_law>,
                "moreau::world: Config::contact_law must model moreau::ContactLaw; see "
                "<moreau/contact/laws/concepts.hpp>");
  static_assert(ContactSolver<typename C::solver>,
                "moreau::world: Config::solver must model moreau::ContactSolver; use "
                "moreau::solvers::automatic<> or moreau::solvers::nonlinear_gauss_seidel<>");
  static_assert(Integrator<typename C::integrator>,
                "moreau::world: Config::integrator must model moreau::Integrator; use "
                "moreau::integrators::moreau_jean");
  static_assert(DragModel<typename C::drag>,
                "moreau::world: Config::drag must model moreau::DragModel; use moreau::drag::none to switch drag off");
  static_assert(BroadPhase<typename C::broad_phase>,
                "moreau::world: Config::broad_phase must model moreau::BroadPhase; use moreau::contact::uniform_grid");
  if constexpr (ContactLaw<typename C::contact_law> && Kinematics<typename C::kinematics>) {
    static_assert(!C::contact_law::has_friction || C::kinematics::has_rotation || C::allow_sliding_without_rolling,
                  "moreau::world: a law with friction needs rotating bodies (spheres roll); use moreau::rigid_body, "
                  "or set 'static constexpr bool allow_sliding_without_rolling = true;' in the config");
  }
  if constexpr (Integrator<typename C::integrator> && ContactLaw<typename C::contact_law>) {
    static_assert(C::integrator::category != integrator_category::event_capturing ||
                      NonSmoothLaw<typename C::contact_law>,
                  "moreau::world: an event-capturing integrator (moreau_jean) needs a non-smooth contact law; use "
                  "contact::signorini_coulomb or contact::frictionless, or an explicit integrator for compliant laws");
  }
  if constexpr (Integrator<typename C::integrator> && ContactLaw<typename C::contact_law>) {
    static_assert(C::integrator::category != integrator_category::explicit_force ||
                      CompliantLaw<typename C::contact_law>,
                  "moreau::world: an explicit integrator (symplectic_euler, velocity_verlet) needs a compliant contact "
                  "law; use contact::hertz_mindlin or contact::linear_spring_dashpot, or moreau_jean for non-smooth laws");
  }
  if constexpr (Kinematics<typename C::kinematics> && is_shape_set_v<typename C::shapes>) {
    static_assert(all_isotropic<typename C::shapes>::value || C::kinematics::has_rotation,
                  "moreau::world: non-spherical shapes must rotate; use moreau::rigid_body");
  }
  return true;
}

}  // namespace moreau::detail
