// SPDX-License-Identifier: MIT
// Linear spring–dashpot contact (Cundall & Strack 1979), a compliant law:
//   F_n = max(0, k_n δ + c_n δ̇),  c_n = 2 ζ sqrt(m* k_n),  ζ = −ln e/sqrt(ln²e + π²)
//   (so a binary collision rebounds with restitution e exactly);
//   F_t = −k_t ξ − c_t u_t, ‖F_t‖ ≤ μ F_n (history ξ, compliant_force.hpp), c_t = 2ζ sqrt(m* k_t).
// Collision time π/sqrt(k_n/m* (1 − ζ²)); critical explicit step 2/ω_n = 2 sqrt(m*/k_n).
#pragma once

#include <cmath>
#include <string_view>

#include <moreau/contact/laws/compliant_force.hpp>
#include <moreau/contact/laws/concepts.hpp>
#include <moreau/contact/laws/impact.hpp>
#include <moreau/core/error.hpp>

namespace moreau::contact {

struct linear_spring_dashpot {
  static constexpr law_family family = law_family::compliant;
  static constexpr int impulse_dim = 3;
  static constexpr bool has_friction = true;

  struct parameters {
    double normal_stiffness = 1e5;      ///< k_n [N/m]; stiffer = smaller overlaps, smaller critical step
    double tangential_ratio = 2.0 / 7;  ///< k_t/k_n [-] (2/7 matches the normal and tangential periods of a sphere)
    double friction = 0.3;              ///< Coulomb μ for unset pairs [-]
    double restitution = 0.5;           ///< e ∈ [0, 1] for unset pairs [-]
  };
  using pair_parameters = frictional_pair;

  [[nodiscard]] static pair_parameters pair_defaults(const parameters& p) noexcept { return {p.friction, p.restitution}; }
  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.normal_stiffness, where, "normal_stiffness");
    require(p.tangential_ratio >= 0 && std::isfinite(p.tangential_ratio), where,
            "tangential_ratio must be finite and >= 0", p.tangential_ratio);
    pair_defaults(p).validate(where);
  }
  static void validate(const pair_parameters& p, std::string_view where) { p.validate(where); }
  [[nodiscard]] static double friction_of(const pair_parameters& p) noexcept { return p.friction; }

  /// overlap δ ≥ 0, overlap rate δ̇ = −u_n, u_t the tangential relative velocity, ξ the history.
  [[nodiscard]] static compliant_force force(const pair_parameters& pair, const parameters& p, double overlap,
                                             double overlap_rate, const vec3<double>& u_t, vec3<double>& xi,
                                             double /*effective_radius*/, double effective_mass, double dt) noexcept {
    const double zeta = detail::damping_ratio(pair.restitution);
    const double k_n = p.normal_stiffness, k_t = p.tangential_ratio * k_n;
    compliant_force f;
    f.normal = k_n * overlap + 2 * zeta * std::sqrt(effective_mass * k_n) * overlap_rate;
    f.tangential = detail::tangential_force(xi, u_t, k_t, 2 * zeta * std::sqrt(effective_mass * k_t), pair.friction,
                                            f.normal, dt);
    f.stiffness = k_n;
    return f;
  }

  /// A priori critical step for the smallest effective mass: 2 sqrt(m*/k_n) [s].
  [[nodiscard]] static double critical_time_step(const parameters& p, double min_effective_mass, double /*r_min*/,
                                                 double /*density*/) noexcept {
    return 2 * std::sqrt(min_effective_mass / p.normal_stiffness);
  }
};

static_assert(CompliantLaw<linear_spring_dashpot>);

}  // namespace moreau::contact
