// SPDX-License-Identifier: MIT
// Euclidean projection onto the Coulomb cone K_μ = {(r_n, r_T) : ‖r_T‖ ≤ μ r_n} in R³,
// components ordered (n, t, s). With ρ = ‖r_T‖:
//   ρ ≤ μ r_n          → r (inside);
//   μ ρ ≤ −r_n         → 0 (inside the polar cone);
//   otherwise          → r_n' = (r_n + μ ρ)/(1 + μ²), r_T' = μ r_n' r_T/ρ (onto the mantle).
#pragma once

#include <cmath>
#include <concepts>

#include <moreau/core/math.hpp>

namespace moreau::math {

template <std::floating_point T>
[[nodiscard]] inline vec3<T> project_onto_cone(const vec3<T>& r, T mu) noexcept {
  const T rho = std::sqrt(r[1] * r[1] + r[2] * r[2]);
  if (r[0] >= T(0) && rho <= mu * r[0]) return r;  // r_n ≥ 0 first: at μ = 0, ρ = 0 ≤ μ r_n = −0 held for r_n < 0
  if (mu * rho <= -r[0]) return vec3<T>::Zero();
  const T rn = (r[0] + mu * rho) / (T(1) + mu * mu);
  const T scale = rho > T(0) ? mu * rn / rho : T(0);
  return {rn, scale * r[1], scale * r[2]};
}

}  // namespace moreau::math
