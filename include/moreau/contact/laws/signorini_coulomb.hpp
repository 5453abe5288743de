// SPDX-License-Identifier: MIT
// Signorini condition + isotropic Coulomb friction at velocity level (MODEL.md eqs. S and C):
//   r = (r_n, r_t, r_s) ∈ K_μ = {‖r_T‖ ≤ μ r_n},  0 ≤ u_n + bias ⊥ r_n ≥ 0,
//   sticking: u_T = 0;  sliding: r_T = −μ r_n u_T/‖u_T‖.
// Normal bias from the impact form (impact.hpp). Refs: Jean (1999) CMAME 177; LMGC90 IQS_CLB /
// RST_CLB; Acary & Brogliato (2008), ch. on frictional contact.
#pragma once

#include <string_view>

#include <moreau/contact/laws/concepts.hpp>
#include <moreau/contact/laws/impact.hpp>

namespace moreau::contact {

/// Frictional non-smooth law, 3 impulse components per contact. Models NonSmoothLaw.
struct signorini_coulomb {
  static constexpr law_family family = law_family::non_smooth;
  static constexpr int impulse_dim = 3;
  static constexpr bool has_friction = true;

  struct parameters {
    double friction = 0.3;         ///< Coulomb μ ≥ 0 for pairs the material table does not set [-]
    double restitution = 0.0;      ///< Newton e ∈ [0, 1] (used by impact::newton only) [-]
    impact form = impact::inelastic;  ///< IQS (gap-activated, e = 0) or Newton restitution
    /// Largest speed at which an overlap is pushed out, 0 = never (impact.hpp) [m/s]
    double recovery_speed = 0.0;
    /// impact::newton: slower approaches get the inelastic form, 0 = none (impact.hpp) [m/s]
    double bounce_speed = 0.0;
  };
  using pair_parameters = frictional_pair;

  [[nodiscard]] static pair_parameters pair_defaults(const parameters& p) noexcept {
    return {p.friction, p.restitution};
  }
  static void validate(const parameters& p, std::string_view where) {
    pair_defaults(p).validate(where);
    detail::check_impact_settings(p, where);
  }
  static void validate(const pair_parameters& p, std::string_view where) { p.validate(where); }
  [[nodiscard]] static double friction_of(const pair_parameters& p) noexcept { return p.friction; }
  static bool normal_bias(const pair_parameters& pair, const parameters& p, double gap, double u_n_begin,
                          double inv_dt, double& bias) noexcept {
    return detail::impact_bias(p, pair.restitution, gap, u_n_begin, inv_dt, bias);
  }
};

static_assert(NonSmoothLaw<signorini_coulomb>);

}  // namespace moreau::contact
