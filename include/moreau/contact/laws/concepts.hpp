// SPDX-License-Identifier: MIT
// Contract of a contact law (DESIGN.md §2, STYLE.md §5.2).
//
// | Associated / expression          | Type                 | Semantics                                   |
// |----------------------------------|----------------------|---------------------------------------------|
// | `L::family`                      | law_family           | non_smooth (impulses, event capturing) or compliant (forces, explicit integrators) |
// | `L::impulse_dim`                 | int (1 or 3)         | components stored per contact: n, or (n, t, s) |
// | `L::has_friction`                | bool                 | a tangential impulse exists                 |
// | `L::parameters`                  | aggregate            | world-wide defaults (friction, restitution, impact form), SI |
// | `L::pair_parameters`             | aggregate            | what the material table stores per pair     |
// | `l.pair_defaults(params)`        | pair_parameters      | the pair entry used when none was set       |
// | `L::normal_bias(pair, params, g, u_n_begin, inv_dt, bias)` | bool | non-smooth: is the contact in the step's problem, and the shift of u_n in the Signorini condition 0 ≤ u_n + bias ⊥ p_n ≥ 0 |
// Everything is O(1) and noexcept in the solver's inner loop.
//
// Why the bias is the law's business: LMGC90's IQS_CLB law and RST_CLB law differ only in
// it (max(0, g/Δt) against e·u_n⁻ for closed contacts), and the solver stays law-agnostic.
#pragma once

#include <concepts>

namespace moreau {

enum class law_family { non_smooth, compliant };

namespace detail {
template <class L> concept declares_law_traits = requires {
  { L::family } -> std::convertible_to<law_family>;
  { L::impulse_dim } -> std::convertible_to<int>;
  { L::has_friction } -> std::convertible_to<bool>;
  typename L::parameters;
  typename L::pair_parameters;
};
template <class L> concept has_valid_dimension = (L::impulse_dim == 1 && !L::has_friction) ||
                                                 (L::impulse_dim == 3 && L::has_friction);
template <class L> concept has_normal_bias =
    requires(const typename L::pair_parameters& pair, const typename L::parameters& p, double x, double& out) {
      { L::normal_bias(pair, p, x, x, x, out) } -> std::convertible_to<bool>;
    };
}  // namespace detail

template <class L> concept ContactLaw = detail::declares_law_traits<L> && detail::has_valid_dimension<L>;

/// A velocity-level law solved by the non-smooth solvers (Signorini + optional Coulomb).
template <class L> concept NonSmoothLaw = ContactLaw<L> && L::family == law_family::non_smooth &&
                                          detail::has_normal_bias<L>;

/// A penalty law giving forces from gaps (for explicit integrators; arrives with issue #4).
template <class L> concept CompliantLaw = ContactLaw<L> && L::family == law_family::compliant;

}  // namespace moreau
