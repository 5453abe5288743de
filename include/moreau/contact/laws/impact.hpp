// SPDX-License-Identifier: MIT
// The two normal impact forms of the non-smooth laws (MODEL.md §4.3), and the per-pair
// parameters (μ, e) that every frictional law stores in the material table.
//  * inelastic (LMGC90 IQS_CLB): 0 ≤ u_n + max(0, g/Δt) ⊥ p_n ≥ 0 for every detected contact.
//    An open contact may close within the step but never attracts or bounces (e = 0).
//  * newton (LMGC90 RST_CLB): 0 ≤ u_n + e u_n⁻ ⊥ p_n ≥ 0 only for contacts closed at the start
//    of the step (g ≤ 0); open ones stay out of the problem this step.
// Neither form ever pushes an overlap out (MODEL.md §4.3): what a step lets in stays. The
// optional overlap recovery (Chrono's "max penetration recovery speed", LMGC90's GAP_SGR_CLB
// without its unbounded speed) asks an overlapping contact (g < 0) to separate at
// min(−g/Δt, v_rec) at least: the bias becomes min(bias, max(g/Δt, −v_rec)). Over one
// Moreau–Jean step that removes a fraction θ of an overlap below v_rec Δt, and the kinetic
// energy it adds is bounded by ½ m v_rec² per contact. v_rec = 0 (the default) is the law
// exactly as MODEL.md states it.
// The optional bounce threshold (Chrono's "min bounce speed", Bullet's and PhysX's bounce
// threshold) gives a contact approaching slower than v_b the inelastic form even under
// impact::newton: a resting contact then never chatters (with e > 0 every closed contact
// that creeps in at round-off speed is asked to bounce), while impacts faster than v_b keep
// their restitution. v_b = 0 (the default) keeps Newton's law for every approach speed.
#pragma once

#include <algorithm>
#include <string_view>

#include <moreau/core/error.hpp>

namespace moreau::contact {

enum class impact { inelastic, newton };

namespace detail {
/// bias of the Signorini condition; returns false when the contact is not in this step's problem.
/// `law` is the law's parameters (form, bounce_speed, recovery_speed), `restitution` the pair's e.
template <class LawParameters>
inline bool impact_bias(const LawParameters& law, double restitution, double gap, double u_n_begin, double inv_dt,
                        double& bias) noexcept {
  if (law.form == impact::inelastic || (law.bounce_speed > 0.0 && -u_n_begin < law.bounce_speed)) {
    bias = std::max(0.0, gap * inv_dt);
  } else {
    if (gap > 0.0) return false;
    bias = restitution * std::min(u_n_begin, 0.0);
  }
  if (law.recovery_speed > 0.0 && gap < 0.0) bias = std::min(bias, std::max(gap * inv_dt, -law.recovery_speed));
  return true;
}

/// Checks the impact settings every non-smooth law's parameters carry.
template <class LawParameters> inline void check_impact_settings(const LawParameters& law, std::string_view where) {
  require(law.recovery_speed >= 0.0 && law.recovery_speed < 1e300, where,
          "overlap recovery_speed must be finite and >= 0", law.recovery_speed);
  require(law.bounce_speed >= 0.0 && law.bounce_speed < 1e300, where, "bounce_speed must be finite and >= 0",
          law.bounce_speed);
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
