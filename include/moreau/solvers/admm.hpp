// SPDX-License-Identifier: MIT
// ADMM on the exact Coulomb problem in De Saxcé's form (De Saxcé & Feng 1991; the splitting of
// Pinocchio 3 and Siconos fc3d_admm, read, not copied): find r ∈ K_μ with
//   û = W r + q + s ∈ K_μ*,  r ⟂ û,   s_α = μ_α ‖u_T,α‖ e_N,  u = W r + q.
// With s frozen this is the convex cone QP  min ½rᵀWr + (q + s)ᵀr over K_μ; ADMM splits r = z,
// z ∈ K_μ, and refreshes s from u(z) after every iteration (the De Saxcé fixed point):
//   r ← (W + ρI)⁻¹ (ρ z − y − q − s)      one shifted solve (delassus_operator.hpp)
//   z ← Π_Kμ(r + y/ρ)                       per contact
//   y ← y + ρ (r − z)                       y → −û at the solution
//   u = W z + q,  s ← μ‖u_T‖ e_N,  stop when the natural-map error at z ≤ tol
// Penalty ρ (the "spectral" rule): L and m, the extreme eigenvalues of W, by power iterations
// (m floored at L·min_eigenvalue_ratio: W is often only semi-definite), ρ = √(L m)·(L/m)^p,
// p = initial_power; every adapt_every iterations, when the primal residual L‖r − z‖ exceeds
// ratio × the dual one ρ‖z − z_prev‖ (both velocities), p grows by power_step (and the other
// way), and W + ρI is factored again. Linear convergence at a rate set by W's spread
// (not by the diagonal dominance NLGS needs), so stiff stacks, mass contrasts and redundant
// contacts converge where NLGS stalls.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>

#include <Eigen/Core>

#include <moreau/contact/local_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/delassus_operator.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/local_solve.hpp>

namespace moreau::solvers {

class admm {
 public:
  struct parameters {
    double tolerance = 1e-6;          ///< natural-map error at which to stop [-]
    int max_iterations = 20000;       ///< cap on ADMM iterations [-]
    int power_iterations = 30;        ///< per extreme eigenvalue of W; more = a sharper first ρ [-]
    double min_eigenvalue_ratio = 1e-9;  ///< floor of m/L (semi-definite W) [-]
    double initial_power = 0.0;       ///< p of the first ρ = √(Lm)(L/m)^p [-]
    double power_step = 0.05;         ///< change of p at an adaptation [-]
    double residual_ratio = 10.0;     ///< primal/dual imbalance that triggers one [-]
    int adapt_every = 10;             ///< iterations between adaptations (each refactors W + ρI) [-]
  };

  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "ADMM tolerance");
    require(p.max_iterations >= 1, where, "ADMM max_iterations must be >= 1", p.max_iterations);
    require(p.power_iterations >= 1, where, "ADMM power_iterations must be >= 1", p.power_iterations);
    require(p.min_eigenvalue_ratio > 0.0 && p.min_eigenvalue_ratio < 1.0, where,
            "ADMM min_eigenvalue_ratio must lie in (0, 1)", p.min_eigenvalue_ratio);
    require(std::isfinite(p.initial_power) && std::abs(p.initial_power) <= 1.0, where,
            "ADMM initial_power must lie in [-1, 1]", p.initial_power);
    require(p.power_step > 0.0 && p.power_step <= 1.0, where, "ADMM power_step must lie in (0, 1]", p.power_step);
    require(p.residual_ratio > 1.0, where, "ADMM residual_ratio must be > 1", p.residual_ratio);
    require(p.adapt_every >= 1, where, "ADMM adapt_every must be >= 1", p.adapt_every);
  }

  /// Solves an assembled problem from the warm start `reaction` (size 3n, or empty for r = 0)
  /// and leaves the last iterate z ∈ K_μ there. Throws moreau::error on an invalid problem.
  /// `accept(z)`, asked every adapt_every iterations, may stop it earlier (natural_map_only).
  template <class Accept = natural_map_only>
  solve_report solve(const contact::local_problem& problem, Eigen::VectorXd& reaction, const parameters& params,
                     Accept&& accept = {}) {
    constexpr std::string_view where = "moreau::solvers::admm::solve";
    contact::validate(problem, where);
    assembled_delassus w(problem);
    return solve_with(w, reaction, params, accept);
  }

  /// The same over any Delassus operator (delassus_operator.hpp).
  template <class Delassus, class Accept = natural_map_only>
  solve_report solve_with(Delassus& w, Eigen::VectorXd& reaction, const parameters& params, Accept&& accept = {}) {
    constexpr std::string_view where = "moreau::solvers::admm::solve";
    validate(params, where);
    const std::size_t n = w.contact_count();
    const Eigen::Index size = Eigen::Index(3 * n);
    if (reaction.size() == 0) reaction = Eigen::VectorXd::Zero(size);
    require(reaction.size() == size, where, "reaction must have 3 entries per contact (size)", reaction.size());
    require(reaction.allFinite(), where, "the warm start must be finite", reaction.norm());
    solve_report report;
    report.finished_by = solver_family::admm;
    if (n == 0) return report;
    const Eigen::VectorXd& q = w.free_velocity();

    extreme_eigenvalues(w, params);
    double power = params.initial_power;
    double rho = penalty(power);
    if (!w.set_shift(rho)) throw_not_factored(rho, where);

    z_ = reaction;
    project(w, z_);
    local_velocity(w, q);
    y_.resize(size);
    for (std::size_t a = 0; a < n; ++a) {  // y = −Π_K*(û): a solved warm start is a fixed point
      const Eigen::Index i = Eigen::Index(3 * a);
      const Eigen::Vector3d hat = modified_velocity(u_.segment<3>(i), w.friction(a));
      y_.segment<3>(i) = -(hat + math::project_onto_cone<double>(Eigen::Vector3d(-hat), w.friction(a)));
    }
    r_ = z_;
    rhs_.resize(size);
    report.error = natural_map_error(w, q);
    report.converged = report.error <= params.tolerance;
    for (int it = 0; it < params.max_iterations && !report.converged; ++it) {
      for (std::size_t a = 0; a < n; ++a) {
        const Eigen::Index i = Eigen::Index(3 * a);
        rhs_.segment<3>(i) = rho * z_.segment<3>(i) - y_.segment<3>(i) - modified_velocity_shift(i, w.friction(a), q);
      }
      w.solve_shifted(rhs_, r_);
      z_previous_ = z_;
      z_ = r_ + y_ / rho;
      project(w, z_);
      y_ += rho * (r_ - z_);
      local_velocity(w, q);
      report.error = natural_map_error(w, q);
      report.converged = report.error <= params.tolerance;
      ++report.iterations;
      if (!std::isfinite(report.error)) break;
      if ((it + 1) % params.adapt_every == 0 && !report.converged) report.converged = accept(z_);
      if ((it + 1) % params.adapt_every == 0 && !report.converged) {
        // Both residuals in velocity units: ‖W‖ ‖r − z‖ (L as ‖W‖) against ρ ‖Δz‖ (Boyd et al.
        // 2011, §3.4.1, balances the two; unscaled, a soft W drives ρ the wrong way).
        const double primal = largest_ * (r_ - z_).norm();
        const double dual = rho * (z_ - z_previous_).norm();
        double next = power;
        if (primal > params.residual_ratio * dual) next += params.power_step;
        else if (dual > params.residual_ratio * primal) next -= params.power_step;
        if (next != power) {
          power = std::clamp(next, -1.0, 1.0);
          rho = penalty(power);
          if (!w.set_shift(rho)) throw_not_factored(rho, where);
          ++penalty_updates_;
        }
      }
    }
    last_penalty_ = rho;
    report.admm_iterations = report.iterations;
    report.measures.natural_map_error = report.error;
    if (std::isfinite(report.error)) reaction = z_;  // else the warm start stays, not NaN
    return report;
  }

  /// L and m of the last solve's W (m after its floor) [1/kg].
  [[nodiscard]] double largest_eigenvalue() const noexcept { return largest_; }
  [[nodiscard]] double smallest_eigenvalue() const noexcept { return smallest_; }
  /// ρ at the end of the last solve, and the number of its re-factorisations so far.
  [[nodiscard]] double last_penalty() const noexcept { return last_penalty_; }
  [[nodiscard]] int penalty_updates() const noexcept { return penalty_updates_; }

 private:
  [[noreturn]] static void throw_not_factored(double rho, std::string_view where) {
    throw error(where, "W + rho I could not be factored (W not symmetric positive semi-definite?)",
                moreau::detail::to_text(rho));
  }

  [[nodiscard]] double penalty(double power) const noexcept {
    return std::sqrt(largest_ * smallest_) * std::pow(largest_ / smallest_, power);
  }

  /// L by power iterations on W, then L − m by power iterations on L I − W, from fixed starts
  /// (deterministic), each Rayleigh quotient kept.
  template <class Delassus> void extreme_eigenvalues(Delassus& w, const parameters& params) {
    const Eigen::Index size = Eigen::Index(3 * w.contact_count());
    Eigen::VectorXd x(size), wx(size);
    for (Eigen::Index i = 0; i < size; ++i) x[i] = 1.0 + 0.1 * double(i % 7);  // not orthogonal to anything simple
    x.normalize();
    double l = 0;
    for (int k = 0; k < params.power_iterations; ++k) {
      w.multiply(x, wx);
      l = x.dot(wx);
      const double norm = wx.norm();
      if (!(norm > 0)) break;
      x = wx / norm;
    }
    largest_ = l > 0 ? l : 1.0;
    for (Eigen::Index i = 0; i < size; ++i) x[i] = 1.0 - 0.1 * double(i % 5);
    x.normalize();
    double shifted = 0;
    for (int k = 0; k < params.power_iterations; ++k) {
      w.multiply(x, wx);
      wx = largest_ * x - wx;
      shifted = x.dot(wx);
      const double norm = wx.norm();
      if (!(norm > 0)) break;
      x = wx / norm;
    }
    smallest_ = std::max(largest_ - shifted, params.min_eigenvalue_ratio * largest_);
  }

  template <class Delassus> static void project(const Delassus& w, Eigen::VectorXd& x) {
    for (std::size_t a = 0; a < w.contact_count(); ++a) {
      const Eigen::Index i = Eigen::Index(3 * a);
      x.segment<3>(i) = math::project_onto_cone<double>(Eigen::Vector3d(x.segment<3>(i)), w.friction(a));
    }
  }

  /// u = W z + q.
  template <class Delassus> void local_velocity(Delassus& w, const Eigen::VectorXd& q) {
    w.multiply(z_, u_);
    u_ += q;
  }

  [[nodiscard]] static Eigen::Vector3d modified_velocity(const Eigen::Vector3d& u, double mu) noexcept {
    return {u[0] + mu * std::hypot(u[1], u[2]), u[1], u[2]};
  }

  /// q_α + s_α with s from the last u.
  [[nodiscard]] Eigen::Vector3d modified_velocity_shift(Eigen::Index i, double mu, const Eigen::VectorXd& q) const {
    Eigen::Vector3d c = q.segment<3>(i);
    c[0] += mu * std::hypot(u_[i + 1], u_[i + 2]);
    return c;
  }

  /// The Siconos natural-map error (local_problem.hpp) at z, with u = W z + q already known.
  template <class Delassus> [[nodiscard]] double natural_map_error(const Delassus& w, const Eigen::VectorXd& q) const {
    double sum = 0;
    for (std::size_t a = 0; a < w.contact_count(); ++a) {
      const Eigen::Index i = Eigen::Index(3 * a);
      sum += detail::natural_map_residual(z_.segment<3>(i), u_.segment<3>(i), w.friction(a)).squaredNorm();
    }
    const double scale = std::max({q.norm(), z_.norm(), u_.norm()});
    return scale < std::numeric_limits<double>::epsilon() ? std::sqrt(sum) : std::sqrt(sum) / scale;
  }

  Eigen::VectorXd r_, z_, z_previous_, y_, u_, rhs_;
  double largest_ = 1, smallest_ = 1, last_penalty_ = 0;
  int penalty_updates_ = 0;
};

}  // namespace moreau::solvers
