// SPDX-License-Identifier: MIT
// The local problem of one step for general rigid bodies (polyhedra, and spheres beside them):
// full lever-arm vectors and world inverse inertia tensors, so W_αα is a general 3×3 block
// (rotations couple the normal and tangential parts). Matrix-free as contact_problem.hpp.
//
// Contact α at world point x_α, lever ℓ_a = x_α − x_a, ℓ_b = x_α − x_b, frame G = [n t s]
// (n from b to a, s = n × t). With [ℓ]× P = ℓ × P and J⁻¹ the world inverse inertia:
//   u_α = Gᵀ[(v_a + ω_a × ℓ_a) − (v_b + ω_b × ℓ_b)]
//   an impulse G p on a (−G p on b):  Δv_a = G p/m_a,  Δω_a = J_a⁻¹ (ℓ_a × G p),  Δv_b, Δω_b opposite
//   W_αα = (1/m_a + 1/m_b) I + Gᵀ([ℓ_a]×ᵀ J_a⁻¹ [ℓ_a]× + [ℓ_b]×ᵀ J_b⁻¹ [ℓ_b]×) G.
// A sphere pair has ℓ ∥ n, and W_αα = diag(w_n, w_t, w_t): such records are flagged isotropic and
// take the exact closed form (the sphere-only fast path); the others take the general local
// solve (solvers/local_solve.hpp, solve_one_contact).
#pragma once

#include <cstdint>
#include <span>

#include <moreau/core/config.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

// 280 bytes for double
template <std::floating_point T> struct rigid_contact_record {
  static constexpr bool has_tangent = true;  ///< always (n, t, s); μ = 0 for a frictionless law
  using impulse_type = vec3<T>;
  std::uint32_t a;         ///< body slot of a
  std::uint32_t b;         ///< body slot of b; the static sentinel slot for a wall
  mat3<T> frame;           ///< columns n (from b to a), t, s = n × t [-]
  vec3<T> lever_a;         ///< contact point − centre of a [m]
  vec3<T> lever_b;         ///< contact point − centre of b (0 for a wall) [m]
  mat3<T> delassus;        ///< W_αα [1/kg]
  vec3<T> impulse;         ///< p over the step, (n, t, s) on a [N s]
  T bias;                  ///< Signorini shift: max(0, g/Δt) or e u_n⁻ [m/s]
  T friction;              ///< μ of the pair [-]
  T inverse_mass_a;        ///< [1/kg]
  T inverse_mass_b;        ///< [1/kg], 0 for a wall
  T inverse_w_n;           ///< 1/W_nn when isotropic (the closed form's divisions, done once) [kg]
  T inverse_w_t;           ///< 1/W_tt when isotropic [kg]
  bool isotropic;          ///< W_αα = diag(w_n, w_t, w_t): closed-form local solve

  [[nodiscard]] vec3<T> normal() const noexcept { return frame.col(0); }
};
static_assert(sizeof(rigid_contact_record<double>) == 280);

/// View of one step's problem. `velocity`, `spin` and `inverse_inertia` hold one extra, static
/// slot at the end that stands for every wall (inverse mass and inertia 0).
template <std::floating_point T> struct rigid_contact_problem {
  using scalar = T;
  using record_type = rigid_contact_record<T>;
  std::span<record_type> contacts;
  std::span<const vec3<T>> free_velocity;    ///< q_α = u_α(v_free) + (bias, 0, 0) [m/s]
  std::span<vec3<T>> velocity;               ///< accumulators, N + 1 entries [m/s]
  std::span<vec3<T>> spin;                   ///< ω accumulators, world frame, N + 1 entries [rad/s]
  std::span<const mat3<T>> inverse_inertia;  ///< J⁻¹ in the world frame, N + 1 entries [1/(kg m²)]

  [[nodiscard]] std::size_t size() const noexcept { return contacts.size(); }

  /// u_α = Gᵀ[(v_a + ω_a × ℓ_a) − (v_b + ω_b × ℓ_b)] (the bias is not included).
  [[nodiscard]] MOREAU_FORCE_INLINE vec3<T> local_velocity(const record_type& c) const noexcept {
    const vec3<T> du = velocity[c.a] + spin[c.a].cross(c.lever_a) - velocity[c.b] - spin[c.b].cross(c.lever_b);
    return c.frame.transpose() * du;
  }

  /// v, ω += M⁻¹ H_α Δp for both bodies of the contact.
  MOREAU_FORCE_INLINE void apply_impulse(const record_type& c, const vec3<T>& dp) const noexcept {
    const vec3<T> P = c.frame * dp;
    velocity[c.a] += c.inverse_mass_a * P;
    velocity[c.b] -= c.inverse_mass_b * P;
    spin[c.a] += inverse_inertia[c.a] * c.lever_a.cross(P);
    spin[c.b] -= inverse_inertia[c.b] * c.lever_b.cross(P);
  }
};

/// W_αα of the operator above.
template <std::floating_point T>
[[nodiscard]] mat3<T> rigid_delassus(const mat3<T>& frame, const vec3<T>& lever_a, const vec3<T>& lever_b,
                                     T inverse_mass_a, T inverse_mass_b, const mat3<T>& inverse_inertia_a,
                                     const mat3<T>& inverse_inertia_b) noexcept {
  const auto cross_matrix = [](const vec3<T>& l) {
    mat3<T> x;
    x << T(0), -l.z(), l.y(), l.z(), T(0), -l.x(), -l.y(), l.x(), T(0);
    return x;
  };
  const mat3<T> la = cross_matrix(lever_a), lb = cross_matrix(lever_b);
  const mat3<T> rotational = la.transpose() * inverse_inertia_a * la + lb.transpose() * inverse_inertia_b * lb;
  mat3<T> w = frame.transpose() * rotational * frame;
  w.diagonal().array() += inverse_mass_a + inverse_mass_b;
  return T(0.5) * (w + w.transpose());  // symmetric up to round-off; made exact
}

}  // namespace moreau::contact
