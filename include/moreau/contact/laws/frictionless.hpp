// SPDX-License-Identifier: MIT
// Signorini condition alone: 0 ≤ u_n + bias ⊥ r_n ≥ 0, one impulse component per contact,
// no tangent basis stored and no tangential solve (DESIGN.md §1).
#pragma once

#include <string_view>

#include <moreau/contact/laws/concepts.hpp>
#include <moreau/contact/laws/impact.hpp>

namespace moreau::contact {

/// Frictionless non-smooth law. Models NonSmoothLaw; the null model of friction.
struct frictionless {
  static constexpr law_family family = law_family::non_smooth;
  static constexpr int impulse_dim = 1;
  static constexpr bool has_friction = false;

  struct parameters {
    double restitution = 0.0;         ///< Newton e ∈ [0, 1] (impact::newton only) [-]
    impact form = impact::inelastic;  ///< IQS (gap-activated, e = 0) or Newton restitution
    /// Largest speed at which an overlap is pushed out, 0 = never (impact.hpp) [m/s]
    double recovery_speed = 0.0;
    /// impact::newton: slower approaches get the inelastic form, 0 = none (impact.hpp) [m/s]
    double bounce_speed = 0.0;
  };
  struct pair_parameters {
    double restitution = 0.0;  ///< e of this material pair [-]
  };

  [[nodiscard]] static pair_parameters pair_defaults(const parameters& p) noexcept { return {p.restitution}; }
  static void validate(const parameters& p, std::string_view where) {
    detail::check_restitution(p.restitution, where);
    detail::check_impact_settings(p, where);
  }
  static void validate(const pair_parameters& p, std::string_view where) {
    detail::check_restitution(p.restitution, where);
  }
  [[nodiscard]] static double friction_of(const pair_parameters&) noexcept { return 0.0; }
  static bool normal_bias(const pair_parameters& pair, const parameters& p, double gap, double u_n_begin,
                          double inv_dt, double& bias) noexcept {
    return detail::impact_bias(p, pair.restitution, gap, u_n_begin, inv_dt, bias);
  }
};

static_assert(NonSmoothLaw<frictionless>);

}  // namespace moreau::contact
