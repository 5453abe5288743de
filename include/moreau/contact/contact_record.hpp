// SPDX-License-Identifier: MIT
// The hot record of one contact in the local problem, laid out for the NLGS inner loop: it
// holds all the solver reads besides the two bodies' velocity records (DESIGN.md §5).
//
// Local operator of a sphere pair (MODEL.md §4.2), with n from b to a, contact point at
// lever ℓ_a behind a's centre and ℓ_b in front of b's centre, frame (n, t, s), t × s = n:
//   u_n = (v_a − v_b)·n
//   u_t = (v_a − v_b)·t − (ℓ_a ω_a + ℓ_b ω_b)·s
//   u_s = (v_a − v_b)·s + (ℓ_a ω_a + ℓ_b ω_b)·t
// and an impulse P = p_n n + p_t t + p_s s on a (−P on b) changes
//   Δv_a = P/m_a,  Δv_b = −P/m_b,  Δω_a = −(ℓ_a/I_a)(p_t s − p_s t),  Δω_b = −(ℓ_b/I_b)(p_t s − p_s t),
// so W_αα = diag(w_n, w_t, w_t) with w_n = 1/m_a + 1/m_b, w_t = w_n + ℓ_a²/I_a + ℓ_b²/I_b
// (= 3.5 w_n for solid spheres touching). A wall is body b with 1/m_b = 0.
// Frictionless records keep only the normal: rotation then never enters (n × n = 0).
#pragma once

#include <cstdint>

#include <moreau/core/absent.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

namespace detail {
struct tangent_tag {};
struct lever_tag {};
}  // namespace detail

template <std::floating_point T> struct tangent_part {
  vec3<T> t;        ///< first tangent, unit, ⟂ n; the second, s = n × t, is not stored
  T inverse_w_t;    ///< 1/w_t [kg]
  T friction;       ///< μ of the pair [-]
};

template <std::floating_point T> struct lever_part {
  T lever_a;        ///< ℓ_a [m]
  T lever_b;        ///< ℓ_b [m]
  T spin_a;         ///< ℓ_a/I_a [1/(kg m)]
  T spin_b;         ///< ℓ_b/I_b [1/(kg m)]
};

/// One contact of the step's problem. ImpulseDim 1 (normal) or 3 (n, t, s).
template <std::floating_point T, int ImpulseDim, bool HasRotation> struct contact_record {
  static constexpr bool has_tangent = ImpulseDim == 3;
  static constexpr bool has_levers = ImpulseDim == 3 && HasRotation;
  using impulse_type = std::conditional_t<has_tangent, vec3<T>, T>;

  std::uint32_t a;     ///< body slot of a
  std::uint32_t b;     ///< body slot of b; the static sentinel slot for a wall
  vec3<T> normal;      ///< from b to a
  T inverse_mass_a;    ///< [1/kg]
  T inverse_mass_b;    ///< [1/kg], 0 for a wall
  T inverse_w_n;       ///< 1/w_n [kg]
  T bias;              ///< Signorini shift: max(0, g/Δt) or e u_n⁻ [m/s]
  impulse_type impulse;  ///< p over the step, (n, t, s) [N s]
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_tangent, tangent_part<T>, detail::tangent_tag> tangent;
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_levers, lever_part<T>, detail::lever_tag> levers;

  /// s = n × t, so n = t × s. Recomputed where it is used rather than stored: 24 bytes less
  /// per record, and at 1e5 bodies each pass over the records comes from memory (written by the
  /// assembly, read and written back by each sweep, read by each check). The same bits as the
  /// stored value, which assembly computed the same way.
  [[nodiscard]] vec3<T> second_tangent() const noexcept
    requires has_tangent
  {
    return normal.cross(tangent.t);
  }
};

// Byte sizes of the hot records (STYLE.md §5.7 rule 6): frictionless 72, Coulomb without
// rotation 128, Coulomb with rotation 160.
static_assert(sizeof(contact_record<double, 1, true>) == 72);
static_assert(sizeof(contact_record<double, 1, false>) == 72);
static_assert(sizeof(contact_record<double, 3, false>) == 128);
static_assert(sizeof(contact_record<double, 3, true>) == 160);

}  // namespace moreau::contact
