// SPDX-License-Identifier: MIT
// The one-contact frictional problem with the other contacts frozen, every form the solvers
// meet (MODEL.md §4.3), in one place: NLGS, projected Jacobi, block Gauss–Seidel and the
// FCLIB tools all call these.
//   K_μ ∋ r ⟂ W_αα r + b + μ‖(W_αα r + b)_T‖e_N ∈ K_μ*
//
// Which method for which W_αα:
//   * W_αα diagonal-isotropic, diag(w_n, w_t, w_t) to 1e-12 (spheres): the exact closed form
//     (r_n = [−b_n/w_n]⁺, r_T = −b_T/w_t clipped radially to μ r_n). For a sphere record
//     (contact_record.hpp) it is written on the record's stored 1/w_n, 1/w_t and impulse.
//   * otherwise, by default, semi-smooth Newton on the Alart–Curnier function (Alart &
//     Curnier 1991; Siconos fc3d_AlartCurnier): Φ(r) = r − P(r − ρ ⊙ (W r + b)) with the
//     normal part projected on R⁺ and the tangent part on the disc of radius μ[r_n − ρ_n u_n]⁺,
//     ρ_n = 1/W_nn, ρ_t = 2/(W_tt + W_ss). Newton converges quadratically from the warm start
//     (the contact's previous impulse), so late sweeps cost one or two 3×3 solves per contact.
//     An Armijo backtracking line search on ½‖Φ‖² globalises it.
//   * fallback, when the chosen method does not converge (singular Jacobian, failed line
//     search; a few % of random ill-conditioned blocks with μ ≳ 1): exact case enumeration
//     (take-off, sticking r = −W⁻¹b, sliding by bracketing a scalar equation in the slip angle
//     θ), the root nearest the start polished by Newton.
//   * local_method::projected_fixed_point: r ← Π_Kμ(r − ρ û(r)), û the De Saxcé modified
//     velocity, with one scalar ρ = 2/(λ_min + λ_max) of sym(W_αα) (a per-component ρ_i = 1/W_ii
//     would change the cone unless ρ_t = ρ_n), halved whenever the step grows. No linear
//     solves, but linear convergence, rate ≈ (λ_max − λ_min)/(λ_max + λ_min), and it stalls more
//     often than Newton on ill-conditioned blocks (then the fallback runs).
// Why Newton first: with rate ~0.5 per fixed-point iteration for a sphere-like W_αα, the fixed
// point needs ~50 iterations per contact per sweep to reach 1e-14, Newton ~3.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <moreau/contact/contact_record.hpp>
#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/math.hpp>

namespace moreau::solvers {

/// The algorithm for a contact whose W_αα is not diagonal-isotropic.
enum class local_method {
  alart_curnier_newton,   ///< semi-smooth Newton + Armijo line search, fixed-point fallback
  projected_fixed_point,  ///< r ← Π_Kμ(r − ρ û) only (slower, no linear solves)
};

/// Settings of one contact's local solve.
struct local_solve_settings {
  local_method method = local_method::alart_curnier_newton;  ///< see the file header [-]
  double tolerance = 1e-14;  ///< relative residual ‖Φ‖ / max(‖r‖, ‖ρ b‖); smaller = more local iterations [-]
  int max_iterations = 30;   ///< Newton iteration cap (also of the polish); the fixed point gets 20× as many [-]
  /// Closed form when W_αα = diag(w_n, w_t, w_t) to 1e-12 relative: exact and cheapest, but it
  /// solves that isotropic block, so turn it off for natural-map targets below ~1e-12 [-]
  bool enable_exact_isotropic = true;
};

/// What one contact's local solve returns.
struct local_solve_result {
  Eigen::Vector3d reaction = Eigen::Vector3d::Zero();  ///< r, (n, t, s) [N s]
  int iterations = 0;        ///< Newton + fixed-point iterations done [-]
  bool converged = false;    ///< the relative residual reached the tolerance [-]
};

namespace detail {

/// The tangential part of an isotropic closed form: (r_t, r_s) scaled radially onto the disc of
/// radius `limit` = μ r_n when outside it (sliding), unchanged inside (sticking).
template <std::floating_point T> MOREAU_FORCE_INLINE void clip_to_disc(T limit, T& rt, T& rs) noexcept {
  const T norm2 = rt * rt + rs * rs;
  if (norm2 > limit * limit) {
    const T scale = norm2 > T(0) ? limit / std::sqrt(norm2) : T(0);
    rt *= scale;
    rs *= scale;
  }
}

/// Per-contact natural-map residual F = r − Π_Kμ(r − (u + μ‖u_T‖e_N)) (Siconos 4.4).
[[nodiscard]] inline Eigen::Vector3d natural_map_residual(const Eigen::Vector3d& r, const Eigen::Vector3d& u,
                                                          double mu) noexcept {
  Eigen::Vector3d shifted = r - u;
  shifted[0] -= mu * std::hypot(u[1], u[2]);
  return r - math::project_onto_cone<double>(shifted, mu);
}

/// W_αα = diag(w_n, w_t, w_t) up to 1e-12 of its largest diagonal entry (assembled sphere
/// blocks carry round-off of ~1e-14 relative off the diagonal).
[[nodiscard]] inline bool is_diagonal_isotropic(const Eigen::Matrix3d& w) noexcept {
  const double eps = 1e-12 * w.diagonal().cwiseAbs().maxCoeff();
  const double off = std::max({std::abs(w(0, 1)), std::abs(w(0, 2)), std::abs(w(1, 0)), std::abs(w(1, 2)),
                               std::abs(w(2, 0)), std::abs(w(2, 1))});
  return off <= eps && std::abs(w(1, 1) - w(2, 2)) <= eps && w(1, 1) > 0;
}

/// Exact local solution for W = diag(w_n, w_t, w_t) (MODEL.md §4.3): no normal–tangent
/// coupling, so r_n = max(0, −b_n/w_n), r_T = −b_T/w_t, then r_T ← μ r_n r_T/‖r_T‖ if outside.
[[nodiscard]] inline Eigen::Vector3d exact_isotropic_solution(double inverse_w_n, double inverse_w_t,
                                                              const Eigen::Vector3d& b, double mu) noexcept {
  const double rn = std::max(0.0, -b[0] * inverse_w_n);
  double rt = -b[1] * inverse_w_t;
  double rs = -b[2] * inverse_w_t;
  clip_to_disc(mu * rn, rt, rs);
  return {rn, rt, rs};
}

/// Alart–Curnier function and one element of its generalised Jacobian. With u = W r + b,
/// d_n = r_n − ρ_n u_n, R = μ[d_n]⁺, z_T = r_T − ρ_t u_T, ẑ = z_T/‖z_T‖, E_T = [0 I₂]:
///   d_n > 0:  Φ_n = ρ_n u_n,   ∂Φ_n = ρ_n W_n·       else  Φ_n = r_n,  ∂Φ_n = e_nᵀ
///   ‖z_T‖ ≤ R (stick):  Φ_T = ρ_t u_T,  ∂Φ_T = ρ_t W_T·
///   ‖z_T‖ > R (slip):   Φ_T = r_T − R ẑ,
///                       ∂Φ_T = E_T − ẑ ∂R − (R/‖z_T‖)(I − ẑẑᵀ)(E_T − ρ_t W_T·),  ∂R = μ(e_nᵀ − ρ_n W_n·)⁺
inline Eigen::Vector3d alart_curnier(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu, double rho_n,
                                     double rho_t, const Eigen::Vector3d& r, Eigen::Matrix3d* jacobian) noexcept {
  const Eigen::Vector3d u = w * r + b;
  Eigen::Vector3d phi;
  const double dn = r[0] - rho_n * u[0];
  if (dn > 0) {
    phi[0] = rho_n * u[0];
    if (jacobian) jacobian->row(0) = rho_n * w.row(0);
  } else {
    phi[0] = r[0];
    if (jacobian) jacobian->row(0) = Eigen::RowVector3d(1, 0, 0);
  }
  const double radius = mu * std::max(0.0, dn);
  const Eigen::Vector2d zt = r.tail<2>() - rho_t * u.tail<2>();
  const double zt_norm = zt.norm();
  if (zt_norm <= radius) {
    phi.tail<2>() = rho_t * u.tail<2>();
    if (jacobian) jacobian->bottomRows<2>() = rho_t * w.bottomRows<2>();
  } else {
    const Eigen::Vector2d zhat = zt / zt_norm;  // zt_norm > radius ≥ 0
    phi.tail<2>() = r.tail<2>() - radius * zhat;
    if (jacobian) {
      Eigen::Matrix<double, 2, 3> et = Eigen::Matrix<double, 2, 3>::Zero();
      et(0, 1) = 1;
      et(1, 2) = 1;
      const Eigen::Matrix<double, 2, 3> dz = et - rho_t * w.bottomRows<2>();
      Eigen::RowVector3d dradius = Eigen::RowVector3d::Zero();
      if (dn > 0) dradius = mu * (Eigen::RowVector3d(1, 0, 0) - rho_n * w.row(0));
      const Eigen::Matrix2d tangent_projector = Eigen::Matrix2d::Identity() - zhat * zhat.transpose();
      jacobian->bottomRows<2>() = et - zhat * dradius - (radius / zt_norm) * tangent_projector * dz;
    }
  }
  return phi;
}

/// One step of the De Saxcé projected fixed point: Π_Kμ(r − ρ(u + μ‖u_T‖e_N)), u = W r + b.
[[nodiscard]] inline Eigen::Vector3d projected_step(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                                    double rho, const Eigen::Vector3d& r) noexcept {
  Eigen::Vector3d uhat = w * r + b;
  uhat[0] += mu * std::hypot(uhat[1], uhat[2]);
  return math::project_onto_cone<double>(r - rho * uhat, mu);
}

/// ‖r − Π(r − û)‖ for one contact, the natural-map residual used to pick the better candidate.
[[nodiscard]] inline double local_residual(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                           const Eigen::Vector3d& r) noexcept {
  return natural_map_residual(r, w * r + b, mu).norm();
}

/// Scalings and the stopping test shared by the local methods.
struct local_scaling {
  double rho_n;      ///< 1/W_nn [kg]
  double rho_t;      ///< 2/(W_tt + W_ss) [kg]
  double b_scale;    ///< ‖(ρ_n b_n, ρ_t b_T)‖ [N s]
  double tolerance;  ///< relative [-]
  /// Converged when ‖Φ‖ ≤ tol · max(‖r‖, ‖ρ b‖).
  [[nodiscard]] double threshold(const Eigen::Vector3d& r) const noexcept {
    return tolerance * std::max({r.norm(), b_scale, std::numeric_limits<double>::min()});
  }
};

[[nodiscard]] inline local_scaling make_scaling(const Eigen::Matrix3d& w, const Eigen::Vector3d& b,
                                                double tolerance) noexcept {
  local_scaling s;
  s.rho_n = 1 / w(0, 0);
  const double tangent_trace = w(1, 1) + w(2, 2);
  s.rho_t = tangent_trace > 0 ? 2 / tangent_trace : s.rho_n;
  s.b_scale = Eigen::Vector3d(s.rho_n * b[0], s.rho_t * b[1], s.rho_t * b[2]).norm();
  s.tolerance = tolerance;
  return s;
}

/// Semi-smooth Newton on the Alart–Curnier function from `result.reaction`, in place.
inline void alart_curnier_newton(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                 const local_scaling& sc, int max_iterations, local_solve_result& result) noexcept {
  Eigen::Vector3d& r = result.reaction;
  Eigen::Matrix3d jacobian, trial_jacobian;
  Eigen::Vector3d phi = alart_curnier(w, b, mu, sc.rho_n, sc.rho_t, r, &jacobian);
  double psi = phi.squaredNorm();
  for (int it = 0; it < max_iterations; ++it) {
    if (std::sqrt(psi) <= sc.threshold(r)) {
      result.converged = true;
      return;
    }
    ++result.iterations;
    // 3×3 Newton step by the adjugate: closed form, no pivoting, and with the Jacobian reuse
    // below cheaper than an LU (benchmarks/README.md, "local solve").
    // Φ and its Jacobian are dimensionless-scaled (ρ W ~ 1): a tiny determinant is singular.
    const Eigen::Vector3d c0 = jacobian.col(1).cross(jacobian.col(2));
    const Eigen::Vector3d c1 = jacobian.col(2).cross(jacobian.col(0));
    const Eigen::Vector3d c2 = jacobian.col(0).cross(jacobian.col(1));
    const double det = jacobian.col(0).dot(c0);
    if (!(std::abs(det) > 1e-14 * std::max(1.0, jacobian.cwiseAbs().maxCoeff()))) return;
    // J⁻¹ = [c0 c1 c2]ᵀ / det, so J⁻¹(−Φ) = −(c0·Φ, c1·Φ, c2·Φ)/det.
    const Eigen::Vector3d step = -Eigen::Vector3d(c0.dot(phi), c1.dot(phi), c2.dot(phi)) / det;
    // Armijo: along a Newton direction d(‖Φ‖²)/dα = −2‖Φ‖², so accept ‖Φ(r + α step)‖² ≤ (1 − 1e-4 α)‖Φ(r)‖².
    // The full step is tried with its Jacobian, which the next iteration then reuses.
    double alpha = 1;
    bool accepted = false;
    for (int k = 0; k < 30 && !accepted; ++k, alpha /= 2) {
      const Eigen::Vector3d trial = r + alpha * step;
      const Eigen::Vector3d trial_phi = alart_curnier(w, b, mu, sc.rho_n, sc.rho_t, trial, &trial_jacobian);
      const double trial_psi = trial_phi.squaredNorm();
      if (trial_psi <= (1 - 1e-4 * alpha) * psi) {
        r = trial;
        phi = trial_phi;
        psi = trial_psi;
        jacobian = trial_jacobian;
        accepted = true;
      }
    }
    if (!accepted) return;
  }
  result.converged = std::sqrt(psi) <= sc.threshold(r);
}

/// De Saxcé projected fixed point from `result.reaction`, in place: one scalar
/// ρ = 2/(λ_min + λ_max) of sym(W), halved whenever the step grows.
inline void projected_fixed_point(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                  const local_scaling& sc, int max_iterations, local_solve_result& result) noexcept {
  Eigen::Vector3d& r = result.reaction;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (w + w.transpose()), Eigen::EigenvaluesOnly);
  const double lambda_min = eigen.eigenvalues()[0], lambda_max = eigen.eigenvalues()[2];
  const double rho0 = lambda_min > 0 ? 2 / (lambda_min + lambda_max) : 1 / std::max(lambda_max, w(0, 0));
  double rho = rho0;
  double previous_step = std::numeric_limits<double>::infinity();
  r = math::project_onto_cone<double>(r, mu);
  for (int it = 0; it < max_iterations; ++it) {
    ++result.iterations;
    const Eigen::Vector3d next = projected_step(w, b, mu, rho, r);
    const double step = (next - r).norm();
    r = next;
    // step ≈ ρ‖û-residual‖: compare with the threshold at the scale of ρ_n, ρ_t.
    if (step <= (rho / rho0) * sc.threshold(r)) {
      result.converged = true;
      return;
    }
    if (step > previous_step && rho > 1e-3 * rho0) rho /= 2;
    previous_step = step;
  }
}

/// Exact case enumeration of the one-contact Coulomb problem (the fallback). Every solution
/// is one of: take-off r = 0 (needs b_n ≥ 0); sticking r = −W⁻¹b inside K_μ (u = 0); or
/// sliding r = r_n d(θ), d = (1, μ cos θ, μ sin θ), t(θ) = (cos θ, sin θ), with u_n = 0 and
/// u_T = −λ t(θ), λ ≥ 0. The normal row gives r_n = −b_n/(W d)_n; multiplied by (W d)_n, the
/// tangent condition u_T × t = 0 becomes the pole-free trigonometric polynomial of degree 2
///   G(θ) = ((W d)_n b_T − b_n (W d)_T) × t(θ)      (at most 4 roots),
/// bracketed on 96 samples of [0, 2π) and bisected; a root is kept when r_n > 0 and λ ≥ 0.
/// Returns the valid candidate nearest to `start` (GS continuity), or false if none.
inline bool enumerate_cases(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                            const Eigen::Vector3d& start, Eigen::Vector3d& out) noexcept {
  bool found = false;
  double best = std::numeric_limits<double>::infinity();
  const auto offer = [&](const Eigen::Vector3d& r) {
    const double d = (r - start).norm();
    if (d < best) {
      best = d;
      out = r;
      found = true;
    }
  };
  if (b[0] >= 0) offer(Eigen::Vector3d::Zero());
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(w);
  if (std::abs(lu.determinant()) > 1e-14 * std::pow(w.cwiseAbs().maxCoeff(), 3)) {
    const Eigen::Vector3d r = lu.solve(-b);
    if (r[0] >= 0 && std::hypot(r[1], r[2]) <= mu * r[0]) offer(r);
  }
  if (mu <= 0) return found;
  // G(θ) and, for the validity test, (W d)_n and (W d)_n u_T·t.
  struct sliding {
    double g, wd_n, scaled_ut_dot_t;
  };
  const auto evaluate = [&](double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    const Eigen::Vector3d wd = w * Eigen::Vector3d(1, mu * c, mu * s);
    const Eigen::Vector2d scaled_ut = wd[0] * b.tail<2>() - b[0] * wd.tail<2>();
    return sliding{scaled_ut[0] * s - scaled_ut[1] * c, wd[0], scaled_ut[0] * c + scaled_ut[1] * s};
  };
  constexpr int samples = 96;
  const double two_pi = 2 * math::pi<double>;
  double theta0 = 0;
  sliding v0 = evaluate(theta0);
  for (int k = 1; k <= samples; ++k) {
    const double theta1 = two_pi * k / samples;
    const sliding v1 = evaluate(theta1);
    if (v0.g == 0 || (v0.g < 0) != (v1.g < 0)) {
      double lo = theta0, hi = theta1, glo = v0.g;
      for (int it = 0; it < 60 && glo != 0; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double gm = evaluate(mid).g;
        if ((gm < 0) == (glo < 0)) {
          lo = mid;
          glo = gm;
        } else {
          hi = mid;
        }
      }
      const sliding root = evaluate(lo);
      // r_n = −b_n/(W d)_n > 0 and λ = −u_T·t = −(scaled u_T·t)/(W d)_n ≥ 0.
      if (root.wd_n != 0) {
        const double rn = -b[0] / root.wd_n;
        const double lambda = -root.scaled_ut_dot_t / root.wd_n;
        if (rn > 0 && lambda >= 0) offer(rn * Eigen::Vector3d(1, mu * std::cos(lo), mu * std::sin(lo)));
      }
    }
    theta0 = theta1;
    v0 = v1;
  }
  return found;
}

}  // namespace detail

/// Solves the one-contact problem K_μ ∋ r ⟂ W r + b + μ‖(W r + b)_T‖e_N ∈ K_μ* from `start`
/// (see the file header for the methods). `w` must have w(0, 0) > 0; b [m/s], r [N s].
/// μ = 0 and diagonal-isotropic W have closed forms; otherwise the chosen method runs and,
/// when it does not converge, the exact case enumeration (polished by Newton) takes over.
[[nodiscard]] inline local_solve_result solve_one_contact(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                                          const Eigen::Vector3d& start,
                                                          const local_solve_settings& settings) noexcept {
  local_solve_result result;
  result.converged = true;
  if (settings.enable_exact_isotropic && detail::is_diagonal_isotropic(w)) {
    result.reaction = detail::exact_isotropic_solution(1 / w(0, 0), 1 / w(1, 1), b, mu);
    return result;
  }
  if (mu == 0) {  // frictionless: r_T = 0, r_n = [−b_n/W_nn]⁺ whatever the coupling
    result.reaction = {std::max(0.0, -b[0] / w(0, 0)), 0, 0};
    return result;
  }
  result.converged = false;
  const detail::local_scaling sc = detail::make_scaling(w, b, settings.tolerance);
  result.reaction = start;
  if (settings.method == local_method::alart_curnier_newton)
    detail::alart_curnier_newton(w, b, mu, sc, settings.max_iterations, result);
  else
    detail::projected_fixed_point(w, b, mu, sc, 20 * settings.max_iterations, result);
  if (result.converged) return result;

  // Fallback: the exact enumeration, polished by Newton; keep the better of the two.
  const Eigen::Vector3d first_try = result.reaction;
  Eigen::Vector3d candidate;
  if (detail::enumerate_cases(w, b, mu, start, candidate)) {
    result.reaction = candidate;
    detail::alart_curnier_newton(w, b, mu, sc, settings.max_iterations, result);
    // The enumeration's root is exact to bisection accuracy even if the polish stalls.
    if (!result.converged)
      result.converged = detail::local_residual(w, b, mu, result.reaction) <=
                         1e3 * settings.tolerance * std::max(result.reaction.norm() * w.cwiseAbs().maxCoeff(), b.norm());
  }
  if (!result.converged && detail::local_residual(w, b, mu, first_try) < detail::local_residual(w, b, mu, result.reaction))
    result.reaction = first_try;
  return result;
}

/// Exact solution for a sphere record with the others frozen (MODEL.md §4.3): W_αα =
/// diag(w_n, w_t, w_t), `u` the current local velocity (accumulators, no bias), so with
/// b = u + bias − W p_old
///   p_n = max(0, p_n,old − (u_n + bias)/w_n),  p_T = p_T,old − u_T/w_t, then clipped to μ p_n.
/// The normal part does not depend on p_T (no coupling), so the radial projection is exact.
template <std::floating_point T, int D, bool R>
[[nodiscard]] MOREAU_FORCE_INLINE typename contact::contact_record<T, D, R>::impulse_type local_solution(
    const contact::contact_record<T, D, R>& c, const typename contact::contact_record<T, D, R>::impulse_type& u) noexcept {
  if constexpr (D == 3) {
    const T pn = std::max(T(0), c.impulse[0] - (u[0] + c.bias) * c.inverse_w_n);
    T pt = c.impulse[1] - u[1] * c.tangent.inverse_w_t;
    T ps = c.impulse[2] - u[2] * c.tangent.inverse_w_t;
    detail::clip_to_disc(c.tangent.friction * pn, pt, ps);
    return {pn, pt, ps};
  } else {
    return std::max(T(0), c.impulse - (u + c.bias) * c.inverse_w_n);
  }
}

namespace detail {
/// solve_one_contact from the record's impulse, for b = u + bias e_N − W p with b_n < 0.
template <std::floating_point T>
[[nodiscard]] vec3<T> general_local_solution(const contact::rigid_contact_record<T>& c, const vec3<T>& b,
                                             const local_solve_settings& settings) noexcept {
  return solve_one_contact(c.delassus.template cast<double>(), b.template cast<double>(), double(c.friction),
                           c.impulse.template cast<double>(), settings)
      .reaction.template cast<T>();
}
}  // namespace detail

/// The local solution of one general contact (polyhedra, mixed pairs) with the others frozen:
/// b = u + bias e_N − W p, closed form when the record is flagged isotropic, else
/// solve_one_contact from the current impulse.
/// Inlined in the sweep: the closed forms (take-off, isotropic on the record's stored 1/W_nn,
/// 1/W_tt), and a call for the others.
template <std::floating_point T>
[[nodiscard]] MOREAU_FORCE_INLINE vec3<T> local_solution(const contact::rigid_contact_record<T>& c, const vec3<T>& u,
                                                         const local_solve_settings& settings) noexcept {
  vec3<T> b = u - c.delassus * c.impulse;
  b[0] += c.bias;
  // Take-off: r = 0 solves the one-contact problem iff b_n ≥ 0 (then û = b + μ‖b_T‖e_N ∈ K*_μ);
  // the open contacts of a pile (gap within the alert distance) skip the Newton solve.
  if (b[0] >= T(0)) return vec3<T>::Zero();
  if (c.isotropic)
    return detail::exact_isotropic_solution(double(c.inverse_w_n), double(c.inverse_w_t), b.template cast<double>(),
                                            double(c.friction))
        .template cast<T>();
  return detail::general_local_solution(c, b, settings);
}

}  // namespace moreau::solvers
