// SPDX-License-Identifier: MIT
// Nonlinear block Gauss–Seidel on an assembled local problem (local_problem.hpp; Jean 1999;
// LMGC90 nlgs "Stored_Delassus_Loops"; Siconos NSGS): W is stored, so contact α reads its
// block row, b_α = q_α + Σ_{β≠α} W_αβ r_β, and solves the one-contact Coulomb problem
//   K_μ ∋ r ⟂ W_αα r + b + μ‖(W_αα r + b)_T‖e_N ∈ K_μ*
// with a general 3×3 W_αα (polyhedra, FCLIB problems), then r_α ← ω r_new + (1−ω) r_α.
//
// Design: the local solver (solve_one_contact) is chosen per contact.
//   * W_αα diagonal-isotropic, diag(w_n, w_t, w_t) (spheres): the exact closed form of
//     MODEL.md §4.3 (r_n = [−b_n/w_n]⁺, r_T = −b_T/w_t clipped radially to μ r_n).
//   * otherwise, by default, semi-smooth Newton on the Alart–Curnier function (Alart &
//     Curnier 1991; Siconos fc3d_AlartCurnier): Φ(r) = r − P(r − ρ ⊙ (W r + b)) with the
//     normal part projected on R⁺ and the tangent part on the disc of radius μ[r_n − ρ_n u_n]⁺,
//     ρ_n = 1/W_nn, ρ_t = 2/(W_tt + W_ss). Newton converges quadratically from the warm start
//     (the contact's previous impulse), so late sweeps cost one or two 3×3 LU solves per contact.
//     An Armijo backtracking line search on ½‖Φ‖² globalises it; if the Jacobian is singular
//     or the search fails, the projected fixed point below takes over from Newton's iterate.
//   * local_method::projected_fixed_point (or the fallback): r ← Π_Kμ(r − ρ û(r)), û the
//     De Saxcé modified velocity, with one scalar ρ = 2/(λ_min + λ_max) of sym(W_αα) (a
//     per-component ρ_i = 1/W_ii would change the cone unless ρ_t = ρ_n), halved whenever the
//     step grows. Linear convergence, rate ≈ (λ_max − λ_min)/(λ_max + λ_min): robust, slower.
// Why Newton first: with rate ~0.5 per fixed-point iteration for a sphere-like W_αα, the
// fixed point needs ~50 iterations per contact per sweep to reach 1e-14, Newton ~3.
//
//   for each block of k sweeps (k = sweeps_per_check):
//     for α in order (fixed, or a fresh split_mix64 permutation per sweep): local solve, apply
//     check: r¹_α = local solve at the current r, not applied → LMGC90 norms + natural map
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/random.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/concepts.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/convergence.hpp>
#include <moreau/solvers/local_problem.hpp>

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
  int max_iterations = 30;   ///< Newton iteration cap; the fixed point gets 20× as many [-]
  bool enable_exact_isotropic = true;  ///< closed form when W_αα = diag(w_n, w_t, w_t) (to 1e-14) [-]
};

/// What one contact's local solve returns.
struct local_solve_result {
  Eigen::Vector3d reaction = Eigen::Vector3d::Zero();  ///< r, (n, t, s) [N s]
  int iterations = 0;        ///< Newton + fixed-point iterations done [-]
  bool converged = false;    ///< the relative residual reached the tolerance [-]
};

namespace detail {

/// W_αα = diag(w_n, w_t, w_t) up to 1e-14 of its largest diagonal entry.
[[nodiscard]] inline bool is_diagonal_isotropic(const Eigen::Matrix3d& w) noexcept {
  const double eps = 1e-14 * w.diagonal().cwiseAbs().maxCoeff();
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
  const double limit = mu * rn;
  const double norm2 = rt * rt + rs * rs;
  if (norm2 > limit * limit) {
    const double scale = norm2 > 0 ? limit / std::sqrt(norm2) : 0.0;
    rt *= scale;
    rs *= scale;
  }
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

}  // namespace detail

/// Solves the one-contact problem K_μ ∋ r ⟂ W r + b + μ‖(W r + b)_T‖e_N ∈ K_μ* from `start`
/// (see the file header for the methods). `w` must have w(0, 0) > 0; b [m/s], r [N s].
[[nodiscard]] inline local_solve_result solve_one_contact(const Eigen::Matrix3d& w, const Eigen::Vector3d& b, double mu,
                                                          const Eigen::Vector3d& start,
                                                          const local_solve_settings& settings) noexcept {
  local_solve_result result;
  if (settings.enable_exact_isotropic && detail::is_diagonal_isotropic(w)) {
    result.reaction = detail::exact_isotropic_solution(1 / w(0, 0), 1 / w(1, 1), b, mu);
    result.converged = true;
    return result;
  }
  const double rho_n = 1 / w(0, 0);
  const double tangent_trace = w(1, 1) + w(2, 2);
  const double rho_t = tangent_trace > 0 ? 2 / tangent_trace : rho_n;
  const Eigen::Vector3d rho_b(rho_n * b[0], rho_t * b[1], rho_t * b[2]);
  const double b_scale = rho_b.norm();
  const auto threshold = [&](const Eigen::Vector3d& r) {
    return settings.tolerance * std::max({r.norm(), b_scale, std::numeric_limits<double>::min()});
  };

  Eigen::Vector3d r = start;
  if (settings.method == local_method::alart_curnier_newton) {
    Eigen::Matrix3d jacobian;
    for (int it = 0; it < settings.max_iterations; ++it) {
      const Eigen::Vector3d phi = detail::alart_curnier(w, b, mu, rho_n, rho_t, r, &jacobian);
      const double psi = phi.squaredNorm();
      if (std::sqrt(psi) <= threshold(r)) {
        result.reaction = r;
        result.converged = true;
        return result;
      }
      ++result.iterations;
      const Eigen::PartialPivLU<Eigen::Matrix3d> lu(jacobian);
      // A (near-)singular Jacobian: leave Newton to the fixed point below.
      if (!(std::abs(lu.determinant()) > 1e-14 * std::max(1.0, jacobian.cwiseAbs().maxCoeff()))) break;
      const Eigen::Vector3d step = lu.solve(-phi);
      // Armijo: along a Newton direction d(½‖Φ‖²)/dα = −‖Φ‖², so accept ‖Φ(r + α step)‖² ≤ (1 − 1e-4 α)‖Φ(r)‖².
      double alpha = 1;
      bool accepted = false;
      for (int k = 0; k < 30 && !accepted; ++k, alpha /= 2) {
        const Eigen::Vector3d trial = r + alpha * step;
        if (detail::alart_curnier(w, b, mu, rho_n, rho_t, trial, nullptr).squaredNorm() <= (1 - 1e-4 * alpha) * psi) {
          r = trial;
          accepted = true;
        }
      }
      if (!accepted) break;
    }
  }

  // Projected fixed point, from Newton's best iterate (or from the start).
  const Eigen::Vector3d newton_reaction = r;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (w + w.transpose()), Eigen::EigenvaluesOnly);
  const double lambda_min = eigen.eigenvalues()[0], lambda_max = eigen.eigenvalues()[2];
  const double rho0 = lambda_min > 0 ? 2 / (lambda_min + lambda_max) : 1 / std::max(lambda_max, w(0, 0));
  double rho = rho0;
  double previous_step = std::numeric_limits<double>::infinity();
  r = math::project_onto_cone<double>(r, mu);
  for (int it = 0; it < 20 * settings.max_iterations; ++it) {
    ++result.iterations;
    const Eigen::Vector3d next = detail::projected_step(w, b, mu, rho, r);
    const double step = (next - r).norm();
    r = next;
    if (step <= (rho / rho0) * threshold(r)) {
      result.converged = true;
      break;
    }
    if (step > previous_step && rho > 1e-3 * rho0) rho /= 2;
    previous_step = step;
  }
  // Keep whichever candidate satisfies the law better.
  if (!result.converged && settings.method == local_method::alart_curnier_newton &&
      detail::local_residual(w, b, mu, newton_reaction) < detail::local_residual(w, b, mu, r))
    r = newton_reaction;
  result.reaction = r;
  return result;
}

/// Block NLGS for local_problem. `Criterion` from solvers/convergence.hpp (criteria::natural_map,
/// qm16, quad, maxm), `Order` from solvers/contact_order.hpp. The object keeps O(n) workspace,
/// so repeated solves of problems of the same size do not allocate; one object per thread.
template <class Criterion = criteria::natural_map, class Order = order::shuffled> class block_gauss_seidel {
 public:
  using criterion = Criterion;
  using order = Order;

  struct parameters {
    double tolerance = 1e-6;     ///< threshold of the criterion; smaller = more sweeps [-]
    int sweeps_per_check = 10;   ///< k: sweeps between two checks; larger = cheaper checks, coarser stop [-]
    int max_checks = 1000;       ///< cap on checks: at most k·max_checks sweeps [-]
    double relaxation = 1.0;     ///< ω ∈ (0, 2): r_α ← ω r_new + (1−ω) r_α [-]
    std::uint64_t seed = 1;      ///< seed of the shuffled order (one permutation per sweep) [-]
    local_solve_settings local{};  ///< the one-contact solver [-]
  };

  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "solver tolerance");
    require(p.sweeps_per_check >= 1, where, "solver sweeps_per_check must be >= 1", p.sweeps_per_check);
    require(p.max_checks >= 1, where, "solver max_checks must be >= 1", p.max_checks);
    require(p.relaxation > 0.0 && p.relaxation < 2.0, where, "solver relaxation must lie in (0, 2)", p.relaxation);
    require_positive(p.local.tolerance, where, "local solver tolerance");
    require(p.local.max_iterations >= 1, where, "local solver max_iterations must be >= 1", p.local.max_iterations);
  }

  /// Solves `problem` from the warm start `reaction` (size 3n, or empty for r = 0) and
  /// leaves the last iterate there. Throws moreau::error on mismatched sizes or W_αα,nn ≤ 0.
  solve_report solve(const local_problem& problem, Eigen::VectorXd& reaction, const parameters& params) {
    constexpr std::string_view where = "moreau::solvers::block_gauss_seidel::solve";
    validate(params, where);
    prepare(problem, reaction, where);
    solve_report report;
    const std::size_t n = problem.contact_count();
    if (n == 0) return report;
    split_mix64 rng(params.seed);
    for (int check = 0; check < params.max_checks; ++check) {
      for (int sweep = 0; sweep < params.sweeps_per_check; ++sweep) {
        if constexpr (Order::is_shuffled) moreau::shuffle(order_.begin(), order_.size(), rng);
        sweep_once(problem, reaction, params);
      }
      report.iterations += params.sweeps_per_check;
      const auto t0 = std::chrono::steady_clock::now();
      report.measures = measure_prepared(problem, reaction, params);
      report.check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++report.checks;
      report.error = Criterion::error(report.measures);
      report.converged = Criterion::converged(report.measures, params.tolerance);
      if (report.converged) break;
    }
    return report;
  }

  /// Both families of convergence measures at `reaction` (size 3n), without changing it.
  convergence_measures measure(const local_problem& problem, const Eigen::VectorXd& reaction,
                               const parameters& params) {
    constexpr std::string_view where = "moreau::solvers::block_gauss_seidel::measure";
    Eigen::VectorXd r = reaction;
    prepare(problem, r, where);
    return measure_prepared(problem, r, params);
  }

 private:
  void prepare(const local_problem& problem, Eigen::VectorXd& reaction, std::string_view where) {
    const std::size_t n = problem.contact_count();
    require(problem.delassus.block_count == n && std::size_t(problem.free_velocity.size()) == 3 * n, where,
            "W, q and mu must describe the same number of contacts (3n entries of q)", problem.free_velocity.size());
    if (reaction.size() == 0) reaction = Eigen::VectorXd::Zero(Eigen::Index(3 * n));
    require(std::size_t(reaction.size()) == 3 * n, where, "reaction must have 3 entries per contact (size)",
            reaction.size());
    for (std::size_t a = 0; a < n; ++a)
      require(problem.delassus.diagonal_block(a)(0, 0) > 0, where, "every W_aa must have W_aa(n, n) > 0 (contact)", a);
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::size_t(0));
    solved_.resize(Eigen::Index(3 * n));
  }

  /// b_α = q_α + Σ_{β≠α} W_αβ r_β.
  static Eigen::Vector3d off_diagonal_load(const local_problem& problem, const Eigen::VectorXd& r, std::size_t a) {
    const block_sparse_matrix& w = problem.delassus;
    Eigen::Vector3d b = problem.free_velocity.segment<3>(Eigen::Index(3 * a));
    for (std::size_t k = w.row_start[a]; k < w.row_start[a + 1]; ++k)
      if (k != w.diagonal[a]) b.noalias() += w.blocks[k] * r.segment<3>(Eigen::Index(3 * w.column[k]));
    return b;
  }

  void sweep_once(const local_problem& problem, Eigen::VectorXd& r, const parameters& params) const {
    const double omega = params.relaxation;
    for (const std::size_t a : order_) {
      const Eigen::Index i = Eigen::Index(3 * a);
      const Eigen::Vector3d b = off_diagonal_load(problem, r, a);
      const Eigen::Vector3d old = r.segment<3>(i);
      const Eigen::Vector3d fresh = solve_one_contact(problem.delassus.diagonal_block(a), b,
                                                      problem.friction[Eigen::Index(a)], old, params.local)
                                        .reaction;
      r.segment<3>(i) = omega == 1.0 ? fresh : Eigen::Vector3d(omega * fresh + (1 - omega) * old);
    }
  }

  convergence_measures measure_prepared(const local_problem& problem, const Eigen::VectorXd& r,
                                        const parameters& params) {
    for (std::size_t a = 0; a < problem.contact_count(); ++a) {
      const Eigen::Index i = Eigen::Index(3 * a);
      solved_.segment<3>(i) = solve_one_contact(problem.delassus.diagonal_block(a), off_diagonal_load(problem, r, a),
                                                problem.friction[Eigen::Index(a)], r.segment<3>(i), params.local)
                                  .reaction;
    }
    return lmgc90_measures(problem, r, solved_);
  }

  std::vector<std::size_t> order_;
  Eigen::VectorXd solved_;
};

}  // namespace moreau::solvers
