// SPDX-License-Identifier: MIT
// Rotation of a rigid body with a full (non-isotropic) inertia tensor, gyroscopic term
// included: the step the polyhedra need (spheres, with isotropic inertia, have no gyroscopic
// term and use the exponential map in moreau_jean.hpp).
//
// State: the orientation q (body → world) and the angular momentum in the body frame,
// Π = I ω, with I = diag(I₁, I₂, I₃) on principal axes. Euler's equations dΠ/dt = Π × ω + Rᵀτ.
//
// Scheme: the implicit midpoint rule on Euler's equations, with the orientation advanced by
// the Cayley transform of h ω_mid,
//   Π⁺ = Π + h Π̄ × ω̄ + h Rᵀτ,   ω̄ = I⁻¹ Π̄,   Π̄ = (Π + Π⁺)/2,
//   q⁺ = q ⊗ (1, h ω̄/2)/‖(1, h ω̄/2)‖   (the quaternion of cay(h ω̄^) = (1 − hω̄^/2)⁻¹(1 + hω̄^/2)).
// Why: without torque, (1 + hω̄^/2) Π⁺ = (1 − hω̄^/2) Π, i.e. Π⁺ = Qᵀ Π with Q = cay(hω̄^) the
// same rotation that advances q, so the world angular momentum L = R Π is conserved exactly,
// and the midpoint rule keeps the quadratic invariants ½ Π·I⁻¹Π (energy) and |Π|² exactly too;
// the error is only the fixed-point tolerance and round-off. The scheme is second order in the
// orientation and symmetric. (An explicit ω update, ω += h I⁻¹(Iω × ω), gains energy and lets
// the intermediate-axis flip drift.) The implicit equation is solved by fixed-point iteration,
// a contraction of rate ≈ h‖ω‖·max I/min I; the step refuses rates ≥ 0.5.
#pragma once

#include <cmath>
#include <limits>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

namespace moreau::integrators {

template <std::floating_point T> struct rigid_rotation_state {
  quat<T> orientation = quat<T>::Identity();  ///< body → world, unit [-]
  vec3<T> body_momentum = vec3<T>::Zero();    ///< Π = I ω in the body frame [kg m²/s]
};

/// ω in the world frame.
template <std::floating_point T>
[[nodiscard]] vec3<T> world_angular_velocity(const rigid_rotation_state<T>& s, const vec3<T>& principal_inertia) {
  return s.orientation * s.body_momentum.cwiseQuotient(principal_inertia);
}

/// L = R Π, the angular momentum in the world frame.
template <std::floating_point T> [[nodiscard]] vec3<T> world_angular_momentum(const rigid_rotation_state<T>& s) {
  return s.orientation * s.body_momentum;
}

/// ½ Π·I⁻¹Π.
template <std::floating_point T>
[[nodiscard]] T rotational_energy(const rigid_rotation_state<T>& s, const vec3<T>& principal_inertia) {
  return T(0.5) * s.body_momentum.dot(s.body_momentum.cwiseQuotient(principal_inertia));
}

/// Sweeps of the fixed point of one step, and its last correction relative to |Π|.
struct rotation_step_report {
  int iterations = 0;
  double residual = 0;
};

/// One step of length h [s] under the world torque τ [N m], constant over the step.
template <std::floating_point T>
rotation_step_report rotate_rigid_body(rigid_rotation_state<T>& s, const vec3<T>& principal_inertia, T h,
                                       const vec3<T>& world_torque = vec3<T>::Zero()) {
  constexpr const char* where = "moreau::integrators::rotate_rigid_body";
  require(principal_inertia.minCoeff() > T(0) && math::all_finite(principal_inertia), where,
          "principal moments of inertia must be finite and > 0", principal_inertia);
  require(std::isfinite(double(h)) && h > T(0), where, "h must be finite and > 0", h);
  const vec3<T> inverse_inertia = principal_inertia.cwiseInverse();
  const T rate = h * (s.body_momentum.cwiseProduct(inverse_inertia)).norm() * principal_inertia.maxCoeff() /
                 principal_inertia.minCoeff();
  require(rate < T(0.5), where,
          "step too large for the rotation: h |omega| max(I)/min(I) must be < 0.5 for the implicit midpoint iteration",
          rate);
  const vec3<T> pi = s.body_momentum;
  const vec3<T> kick = h * (s.orientation.conjugate() * world_torque);
  vec3<T> next = pi + kick;
  rotation_step_report report;
  const T scale = std::max(pi.norm(), std::numeric_limits<T>::min());
  for (; report.iterations < 100; ++report.iterations) {
    const vec3<T> mid = T(0.5) * (pi + next);
    const vec3<T> updated = pi + h * mid.cross(mid.cwiseProduct(inverse_inertia)) + kick;
    report.residual = double((updated - next).norm() / scale);
    next = updated;
    if (report.residual <= 4 * double(std::numeric_limits<T>::epsilon())) break;
  }
  const vec3<T> omega_mid = (T(0.5) * (pi + next)).cwiseProduct(inverse_inertia);
  const vec3<T> b = T(0.5) * h * omega_mid;
  const quat<T> increment = quat<T>(T(1), b.x(), b.y(), b.z()).normalized();
  s.orientation = (s.orientation * increment).normalized();
  s.body_momentum = next;
  return report;
}

}  // namespace moreau::integrators
