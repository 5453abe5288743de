// SPDX-License-Identifier: MIT
// What a compliant (penalty) law returns for one contact, and the tangential-history update
// shared by the compliant laws: the elastic tangential displacement ξ lives in the tangent
// plane, is rotated with it each step (ξ ← ξ − (ξ·n)n, rescaled to keep its length), grows by
// u_t Δt, and is cut back to the Coulomb limit when the contact slides (ξ = −(F_t + c_t u_t)/k_t,
// the LIGGGHTS "shear history" rule).
#pragma once

#include <cmath>

#include <moreau/core/math.hpp>

namespace moreau::contact {

struct compliant_force {
  double normal = 0;                            ///< F_n ≥ 0 along n, on body a [N]
  vec3<double> tangential = vec3<double>::Zero();  ///< F_t ⟂ n, on body a [N]
  double stiffness = 0;                         ///< dF_n/dδ at this overlap, for the critical step [N/m]
};

namespace detail {
/// Rotates the history into the new tangent plane, keeping its length.
inline void rotate_history(vec3<double>& xi, const vec3<double>& n) noexcept {
  const double len = xi.norm();
  xi -= xi.dot(n) * n;
  const double new_len = xi.norm();
  if (new_len > 0) xi *= len / new_len;
}
/// Spring–dashpot tangential force with Coulomb cap; updates the history ξ.
inline vec3<double> tangential_force(vec3<double>& xi, const vec3<double>& u_t, double k_t, double c_t, double mu,
                                     double f_n, double dt) noexcept {
  xi += dt * u_t;
  vec3<double> f_t = -k_t * xi - c_t * u_t;
  const double limit = mu * f_n;
  const double norm = f_t.norm();
  if (norm > limit) {
    f_t *= norm > 0 ? limit / norm : 0.0;
    xi = k_t > 0 ? vec3<double>(-(f_t + c_t * u_t) / k_t) : vec3<double>::Zero();
  }
  return f_t;
}
/// β' = −ln e / sqrt(ln² e + π²) ∈ [0, 1]: the damping ratio that gives restitution e for a
/// linear oscillator (Tsuji et al. 1992); e = 0 is capped at critical damping.
inline double damping_ratio(double restitution) noexcept {
  if (restitution <= 0) return 1.0;
  const double l = std::log(restitution);
  return -l / std::sqrt(l * l + math::pi<double> * math::pi<double>);
}
}  // namespace detail

}  // namespace moreau::contact
