// SPDX-License-Identifier: MIT
// The two normal impact forms of the non-smooth laws (MODEL.md §4.3), and the per-pair
// parameters (μ, e) that every frictional law stores in the material table.
//  * inelastic (LMGC90 IQS_CLB): 0 ≤ u_n + max(0, g/Δt) ⊥ p_n ≥ 0 for every detected contact.
//    An open contact may close within the step but never attracts or bounces (e = 0).
//  * newton (LMGC90 RST_CLB): 0 ≤ u_n + e u_n⁻ ⊥ p_n ≥ 0 only for contacts closed at the start
//    of the step (g ≤ 0); open ones stay out of the problem this step.
#pragma once

#include <algorithm>
#include <string_view>

#include <moreau/core/error.hpp>

namespace moreau::contact {

enum class impact { inelastic, newton };

namespace detail {
/// bias of the Signorini condition; returns false when the contact is not in this step's problem.
inline bool impact_bias(impact form, double restitution, double gap, double u_n_begin, double inv_dt,
                        double& bias) noexcept {
  if (form == impact::inelastic) {
    bias = std::max(0.0, gap * inv_dt);
    return true;
  }
  if (gap > 0.0) return false;
  bias = restitution * std::min(u_n_begin, 0.0);
  return true;
}

inline void check_restitution(double restitution, std::string_view where) {
  require_in_range(restitution, 0.0, 1.0, where, "restitution");
}
inline void check_friction(double friction, std::string_view where) {
  require(friction >= 0.0 && friction < 1e300, where, "friction must be finite and >= 0", friction);
}
}  // namespace detail

/// What the material table stores for a pair under a frictional law: μ and e.
struct frictional_pair {
  double friction = 0.3;     ///< Coulomb μ ≥ 0 of this material pair [-]
  double restitution = 0.0;  ///< restitution e ∈ [0, 1] of this material pair [-]

  void validate(std::string_view where) const {
    detail::check_friction(friction, where);
    detail::check_restitution(restitution, where);
  }
};

}  // namespace moreau::contact
