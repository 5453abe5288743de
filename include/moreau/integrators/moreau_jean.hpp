// SPDX-License-Identifier: MIT
// Moreau–Jean θ-method (MODEL.md §4.1, eq. MJ; Jean 1999):
//   q_m     = q_i + (1−θ) Δt v_i                     detection configuration ("Coorm")
//   M(v_{i+1} − v_i) = Δt F_ext + H p                 velocity level, impulses p
//   q_{i+1} = q_i + Δt[(1−θ) v_i + θ v_{i+1}] = q_m + θ Δt v_{i+1}
// Orientations: R_{i+1} = exp(Δt ω_{i+θ}) R_i with ω_{i+θ} = (1−θ)ω_i + θ ω_{i+1}, renormalised.
// θ = 1/2 integrates a constant force exactly (free fall) and is LMGC90's usual choice.
//
// step() is the whole step, stage by stage in the order the data flows; the world offers the
// stages (scene/world.hpp) and the θ-method kernels below.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/integrators/concepts.hpp>

namespace moreau::integrators {

struct moreau_jean {
  static constexpr integrator_category category = integrator_category::event_capturing;

  struct parameters {
    double theta = 0.5;  ///< θ ∈ [0.5, 1]: 0.5 is second-order in smooth phases, 1 is most dissipative [-]
    /// Step guard: max ‖v‖Δt over the bodies must stay ≤ this fraction of the smallest radius,
    /// otherwise step() refuses with moreau::error; larger allows tunnelling risk [-]
    double max_displacement_ratio = 0.5;
  };

  static void validate(const parameters& p, std::string_view where) {
    require_in_range(p.theta, 0.5, 1.0, where, "theta");
    require_positive(p.max_displacement_ratio, where, "max_displacement_ratio");
  }

  /// One step of a world's stages `s` over Δt.
  template <class Stages, class T> static void step(Stages& s, T dt) {
    const T theta = s.theta();
    s.predict(dt, theta);         // state check and step guard; q_m = q + (1−θ)Δt v (R_m)
    s.detect();                   // broad + narrow phase at q_m, within the alert distance
    s.match();                    // last step's contacts found (contact order, warm-start index)
    s.free_velocity(dt);          // v_free = v + Δt (g + drag), ω_free
    s.assemble(dt);               // local problem: W_αα, q_α = H_αᵀ v_free + bias, μ, warm start
    s.solve();                    // the Solver policy: impulses p, v_{i+1} = v_free + M⁻¹ H p
    s.update(dt, theta);          // q = q_m + θΔt v_{i+1}, orientations, v ← v_{i+1}
    s.store_contacts(dt, theta);  // memory for the next step; interpenetration at the step end
  }

  /// q_m = q + (1−θ)Δt v.
  template <class T>
  static void predict(const std::vector<vec3<T>>& q, const std::vector<vec3<T>>& v, T dt, T theta,
                      std::vector<vec3<T>>& q_m) {
    q_m.resize(q.size());
    const T h = (T(1) - theta) * dt;
    MOREAU_OMP(parallel for schedule(static) if (q.size() > parallel_minimum))
    for (std::size_t i = 0; i < q.size(); ++i) q_m[i] = q[i] + h * v[i];
  }

  /// q ← q_m + θΔt v_{i+1}.
  template <class T>
  static void update_positions(const std::vector<vec3<T>>& q_m, const vec3<T>* v_next, T dt, T theta,
                               std::vector<vec3<T>>& q) {
    const T h = theta * dt;
    MOREAU_OMP(parallel for schedule(static) if (q.size() > parallel_minimum))
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = q_m[i] + h * v_next[i];
  }

  /// R ← exp(Δt ω_{i+θ}) R, renormalised; ω ← ω_{i+1}.
  template <class T>
  static void update_orientations(std::vector<quat<T>>& R, std::vector<vec3<T>>& omega, const vec3<T>* omega_next,
                                  T dt, T theta) {
    MOREAU_OMP(parallel for schedule(static) if (R.size() > parallel_minimum))
    for (std::size_t i = 0; i < R.size(); ++i) {
      const vec3<T> w = (T(1) - theta) * omega[i] + theta * omega_next[i];
      if (w.squaredNorm() > 0) R[i] = (math::exp_map<T>(dt * w) * R[i]).normalized();  // no spin: R stays
      omega[i] = omega_next[i];
    }
  }
};

static_assert(Integrator<moreau_jean>);

}  // namespace moreau::integrators
