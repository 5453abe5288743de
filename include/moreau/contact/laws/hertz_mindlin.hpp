// SPDX-License-Identifier: MIT
// Hertz–Mindlin (no-slip) contact with Tsuji damping, the soft-DEM standard (Tsuji et al.
// 1992; as in LIGGGHTS "hertz/history" and YADE's HM law), for identical materials:
//   1/E* = 2(1 − ν²)/E,  1/G* = 4(2 − ν)(1 + ν)/E,  R* = r_a r_b/(r_a + r_b),  m* likewise;
//   S_n = 2E* sqrt(R* δ),  S_t = 8G* sqrt(R* δ);
//   F_n = max(0, (4/3)E* sqrt(R*) δ^{3/2} + 2 sqrt(5/6) β sqrt(S_n m*) δ̇),
//   F_t = −S_t ξ − 2 sqrt(5/6) β sqrt(S_t m*) u_t, ‖F_t‖ ≤ μ F_n,
//   β = −ln e/sqrt(ln²e + π²).
// Critical step: the Rayleigh time T_R = π r sqrt(ρ/G)/(0.1631 ν + 0.8766) of the smallest
// sphere bounds it a priori; the stiffest live contact gives 2 sqrt(m*/S_n) (both reported).
#pragma once

#include <cmath>
#include <string_view>

#include <moreau/contact/laws/compliant_force.hpp>
#include <moreau/contact/laws/concepts.hpp>
#include <moreau/contact/laws/impact.hpp>
#include <moreau/core/error.hpp>

namespace moreau::contact {

struct hertz_mindlin {
  static constexpr law_family family = law_family::compliant;
  static constexpr int impulse_dim = 3;
  static constexpr bool has_friction = true;

  struct parameters {
    double young_modulus = 7e10;  ///< E [Pa] (glass 7e10); stiffer = smaller overlaps and steps
    double poisson_ratio = 0.3;   ///< ν ∈ (−1, 0.5) [-]
    double friction = 0.3;        ///< Coulomb μ for unset pairs [-]
    double restitution = 0.5;     ///< e ∈ [0, 1] for unset pairs [-]
  };
  using pair_parameters = frictional_pair;

  [[nodiscard]] static pair_parameters pair_defaults(const parameters& p) noexcept { return {p.friction, p.restitution}; }
  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.young_modulus, where, "young_modulus");
    require(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5, where, "poisson_ratio must lie in (-1, 0.5)",
            p.poisson_ratio);
    pair_defaults(p).validate(where);
  }
  static void validate(const pair_parameters& p, std::string_view where) { p.validate(where); }
  [[nodiscard]] static double friction_of(const pair_parameters& p) noexcept { return p.friction; }

  [[nodiscard]] static double effective_young(const parameters& p) noexcept {
    return p.young_modulus / (2 * (1 - p.poisson_ratio * p.poisson_ratio));
  }
  [[nodiscard]] static double effective_shear(const parameters& p) noexcept {
    return p.young_modulus / (4 * (2 - p.poisson_ratio) * (1 + p.poisson_ratio));
  }

  [[nodiscard]] static compliant_force force(const pair_parameters& pair, const parameters& p, double overlap,
                                             double overlap_rate, const vec3<double>& u_t, vec3<double>& xi,
                                             double effective_radius, double effective_mass, double dt) noexcept {
    const double beta = detail::damping_ratio(pair.restitution);
    const double a = std::sqrt(effective_radius * overlap);  // contact radius
    const double e_star = effective_young(p), g_star = effective_shear(p);
    const double s_n = 2 * e_star * a, s_t = 8 * g_star * a;
    const double c = 2 * std::sqrt(5.0 / 6.0) * beta;
    compliant_force f;
    f.normal = 4.0 / 3.0 * e_star * a * overlap + c * std::sqrt(s_n * effective_mass) * overlap_rate;
    f.tangential = detail::tangential_force(xi, u_t, s_t, c * std::sqrt(s_t * effective_mass), pair.friction, f.normal, dt);
    f.stiffness = s_n;
    return f;
  }

  /// Rayleigh time of the smallest sphere [s] (a priori, independent of impact speed).
  [[nodiscard]] static double critical_time_step(const parameters& p, double /*min_effective_mass*/, double r_min,
                                                 double density) noexcept {
    const double shear = p.young_modulus / (2 * (1 + p.poisson_ratio));
    return math::pi<double> * r_min * std::sqrt(density / shear) / (0.1631 * p.poisson_ratio + 0.8766);
  }
};

static_assert(CompliantLaw<hertz_mindlin>);

}  // namespace moreau::contact
