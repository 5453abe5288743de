// SPDX-License-Identifier: MIT
// The assembled local problem of one step, matrix-free (LMGC90 "Exchange_Local_Global"):
// body velocity accumulators v = v_free + M⁻¹ Σ_α H_α p_α, so the local velocity of contact
// α is u_α = H_αᵀ v = W_αα p_α + Σ_{β≠α} W_αβ p_β + H_αᵀ v_free, without storing any W_αβ.
// The kernels below are the only places that know H_α (contact_record.hpp derives it).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include <moreau/contact/contact_record.hpp>
#include <moreau/core/absent.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

namespace detail {
struct spin_span_tag {};
}

template <class Record> struct record_scalar;
template <std::floating_point T, int D, bool R> struct record_scalar<contact_record<T, D, R>> {
  using type = T;
};

/// View of one step's problem. `velocity` and `spin` hold one extra, static slot at the end
/// that stands for every wall: its inverse mass is 0, so it never changes.
template <class Record> struct contact_problem {
  using record_type = Record;
  using scalar = typename record_scalar<Record>::type;
  using impulse_type = typename Record::impulse_type;
  static constexpr bool has_tangent = Record::has_tangent;
  static constexpr bool has_spin = Record::has_levers;

  std::span<Record> contacts;
  std::span<const impulse_type> free_velocity;  ///< q_α = H_αᵀ v_free + (bias, 0, 0) [m/s]
  std::span<vec3<scalar>> velocity;             ///< accumulators, N + 1 entries [m/s]
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_spin, std::span<vec3<scalar>>, detail::spin_span_tag> spin;
  /// Σ_α ‖q_α‖² (in double, contact by contact in order) where the assembly summed it and
  /// leaves `free_velocity` empty: a check then needs no q_α, only this sum. Negative: the
  /// checks sum `free_velocity` themselves.
  double free_velocity_squared_sum = -1;
  /// For a coloured order (solvers/contact_colouring.hpp): the first record of each group, then
  /// size(); no two records of a group but the last share a body other than the static slot,
  /// the last group is solved by one thread. Empty: no groups.
  std::span<const std::uint32_t> group_start{};

  [[nodiscard]] std::size_t size() const noexcept { return contacts.size(); }

  /// u_α = H_αᵀ v from the accumulators (the bias is not included).
  [[nodiscard]] MOREAU_FORCE_INLINE impulse_type local_velocity(const Record& c) const noexcept {
    const vec3<scalar> dv = velocity[c.a] - velocity[c.b];
    if constexpr (has_tangent) {
      if constexpr (has_spin) {
        const vec3<scalar> w = c.levers.lever_a * spin[c.a] + c.levers.lever_b * spin[c.b];
        const vec3<scalar> s = c.second_tangent();
        return {dv.dot(c.normal), dv.dot(c.tangent.t) - w.dot(s), dv.dot(s) + w.dot(c.tangent.t)};
      } else {
        return {dv.dot(c.normal), dv.dot(c.tangent.t), dv.dot(c.second_tangent())};
      }
    } else {
      return dv.dot(c.normal);
    }
  }

  /// u_n = n·(v_a − v_b): the normal part of u_α alone (a sphere's spin has no normal part).
  [[nodiscard]] MOREAU_FORCE_INLINE scalar normal_velocity(const Record& c) const noexcept {
    return (velocity[c.a] - velocity[c.b]).dot(c.normal);
  }

  /// v += M⁻¹ H_α Δp for both bodies of the contact. InColour: not for the static slot, which
  /// only ever adds 0; the contacts of one colour share no body but that slot, so they can be
  /// applied by several threads at once.
  template <bool InColour = false>
  MOREAU_FORCE_INLINE void apply_impulse(const Record& c, const impulse_type& dp) const noexcept {
    const bool to_b = !InColour || c.b + 1 != velocity.size();
    if constexpr (has_tangent) {
      const vec3<scalar> s = c.second_tangent();
      const vec3<scalar> P = dp[0] * c.normal + dp[1] * c.tangent.t + dp[2] * s;
      velocity[c.a] += c.inverse_mass_a * P;
      if (to_b) velocity[c.b] -= c.inverse_mass_b * P;
      if constexpr (has_spin) {
        const vec3<scalar> nxP = dp[1] * s - dp[2] * c.tangent.t;
        spin[c.a] -= c.levers.spin_a * nxP;
        if (to_b) spin[c.b] -= c.levers.spin_b * nxP;
      }
    } else {
      velocity[c.a] += (c.inverse_mass_a * dp) * c.normal;
      if (to_b) velocity[c.b] -= (c.inverse_mass_b * dp) * c.normal;
    }
  }
};

/// Diagonal of W_αα for the sphere operator: w_n, or (w_n, w_t, w_t).
template <std::floating_point T, int D, bool R>
[[nodiscard]] MOREAU_FORCE_INLINE typename contact_record<T, D, R>::impulse_type delassus_diagonal(
    const contact_record<T, D, R>& c) noexcept {
  if constexpr (D == 3) {
    const T wt = T(1) / c.tangent.inverse_w_t;
    return {T(1) / c.inverse_w_n, wt, wt};
  } else {
    return T(1) / c.inverse_w_n;
  }
}

}  // namespace moreau::contact
