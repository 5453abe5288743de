// SPDX-License-Identifier: MIT
// Semi-smooth Newton on the Alart–Curnier function of the whole stored problem (Alart & Curnier
// 1991; Siconos fc3d_nonsmooth_Newton_AlartCurnier, read, not copied), with an Armijo line
// search on ½‖Φ‖². Per contact, with u = W r + q, ρ_n = 1/W_αα,nn, ρ_t = 2/(W_αα,tt + W_αα,ss):
//   d_n = r_n − ρ_n u_n,  R = μ[d_n]⁺,  z_T = r_T − ρ_t u_T,  ẑ = z_T/‖z_T‖,
//   Φ_n = r_n − [d_n]⁺,   Φ_T = r_T − Π_{disc R}(z_T),
// the same function as the one-contact solver (local_solve.hpp) with the coupling kept: the
// generalised Jacobian is J = A + B W, A = ∂Φ/∂r and B = ∂Φ/∂u block-diagonal. Each iteration
// solves (J + δI) d = −Φ by sparse LU; the tiny δ (relative 1e-12) keeps J invertible where W is
// only semi-definite (a plank on four contacts), which then selects one of the equivalent
// solutions. Newton identifies the active set (which contacts stick, slide, open) and then
// converges quadratically: a few iterations where a fixed-point method (NLGS, ADMM) creeps along
// a flat direction. Away from the solution it can stall; it says so and the caller goes on with
// ADMM (automatic.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <moreau/contact/local_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/local_problem.hpp>

namespace moreau::solvers {

/// Φ_α and its partial derivatives A = ∂Φ_α/∂r_α, B = ∂Φ_α/∂u_α at (r, u) (see the file header).
struct alart_curnier_parts {
  Eigen::Vector3d phi;
  Eigen::Matrix3d by_reaction;  ///< A
  Eigen::Matrix3d by_velocity;  ///< B

  alart_curnier_parts(const Eigen::Vector3d& r, const Eigen::Vector3d& u, double mu, double rho_n, double rho_t) noexcept {
    by_reaction.setZero();
    by_velocity.setZero();
    const double dn = r[0] - rho_n * u[0];
    if (dn > 0) {
      phi[0] = rho_n * u[0];
      by_velocity(0, 0) = rho_n;
    } else {
      phi[0] = r[0];
      by_reaction(0, 0) = 1;
    }
    const double radius = mu * std::max(0.0, dn);
    const Eigen::Vector2d zt = r.tail<2>() - rho_t * u.tail<2>();
    const double zt_norm = zt.norm();
    if (zt_norm <= radius) {  // stick: Φ_T = ρ_t u_T
      phi.tail<2>() = rho_t * u.tail<2>();
      by_velocity(1, 1) = by_velocity(2, 2) = rho_t;
      return;
    }
    // slip: Φ_T = r_T − R ẑ, ∂ẑ = (I − ẑẑᵀ) ∂z_T/‖z_T‖, ∂z_T/∂r = E_T, ∂z_T/∂u = −ρ_t E_T,
    // ∂R/∂r = μ e_nᵀ, ∂R/∂u = −μρ_n e_nᵀ (when d_n > 0)
    const Eigen::Vector2d zhat = zt / zt_norm;
    phi.tail<2>() = r.tail<2>() - radius * zhat;
    const Eigen::Matrix2d bend = (radius / zt_norm) * (Eigen::Matrix2d::Identity() - zhat * zhat.transpose());
    by_reaction.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() - bend;
    by_velocity.bottomRightCorner<2, 2>() = rho_t * bend;
    if (dn > 0) {
      by_reaction.bottomLeftCorner<2, 1>() = -mu * zhat;
      by_velocity.bottomLeftCorner<2, 1>() = mu * rho_n * zhat;
    }
  }
};

class semismooth_newton {
 public:
  struct parameters {
    double tolerance = 1e-8;   ///< natural-map error at which to stop [-]
    int max_iterations = 50;   ///< Newton iterations (one sparse LU each) [-]
    int max_backtracks = 30;   ///< halvings of the step in the line search [-]
    double armijo = 1e-4;      ///< sufficient decrease: ψ(r + t d) ≤ (1 − 2 armijo t) ψ(r) [-]
  };

  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "Newton tolerance");
    require(p.max_iterations >= 1, where, "Newton max_iterations must be >= 1", p.max_iterations);
    require(p.max_backtracks >= 1, where, "Newton max_backtracks must be >= 1", p.max_backtracks);
    require(p.armijo > 0.0 && p.armijo < 0.5, where, "Newton armijo must lie in (0, 0.5)", p.armijo);
  }

  /// Solves from the warm start `reaction` (size 3n, or empty for r = 0) and leaves the last
  /// accepted iterate there. report.converged: the natural-map error reached the tolerance, or
  /// `accept(r)`, asked after every iteration, held (natural_map_only: never).
  template <class Accept = natural_map_only>
  solve_report solve(const contact::local_problem& problem, Eigen::VectorXd& reaction, const parameters& params,
                     Accept&& accept = {}) {
    constexpr std::string_view where = "moreau::solvers::semismooth_newton::solve";
    validate(params, where);
    contact::validate(problem, where);
    const std::size_t n = problem.contact_count();
    const Eigen::Index size = Eigen::Index(3 * n);
    if (reaction.size() == 0) reaction = Eigen::VectorXd::Zero(size);
    require(reaction.size() == size, where, "reaction must have 3 entries per contact (size)", reaction.size());
    solve_report report;
    report.finished_by = solver_family::newton;
    if (n == 0) return report;
    // The factorisation lives for one solve: the solver object stays movable (the world is).
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    prepare(problem, lu);
    double psi = evaluate(problem, reaction);
    report.error = natural_map_error(problem, reaction);
    report.converged = report.error <= params.tolerance;
    Eigen::VectorXd trial(size), step(size);
    for (int it = 0; it < params.max_iterations && !report.converged; ++it) {
      assemble_jacobian(problem);
      lu.factorize(jacobian_);
      if (lu.info() != Eigen::Success) break;
      step = lu.solve(-phi_);
      if (!step.allFinite()) break;
      // Armijo on ψ = ½‖Φ‖²: with J d = −Φ the directional derivative is −2ψ.
      double t = 1, trial_psi = psi;
      bool accepted = false;
      for (int k = 0; k < params.max_backtracks; ++k, t *= 0.5) {
        trial = reaction + t * step;
        trial_psi = evaluate(problem, trial);
        if (trial_psi <= (1 - 2 * params.armijo * t) * psi) {
          accepted = true;
          break;
        }
      }
      ++report.iterations;
      if (!accepted) {
        evaluate(problem, reaction);  // Φ and the parts of the kept iterate
        break;
      }
      reaction = trial;
      psi = trial_psi;
      report.error = natural_map_error(problem, reaction);
      report.converged = report.error <= params.tolerance || accept(reaction);
    }
    // Φ = 0 puts r in K_μ only at the limit: the returned impulses are projected onto the cone
    // (a move of the order of the residual), so that every impulse is admissible, as NLGS's are.
    for (std::size_t a = 0; a < n; ++a) {
      const Eigen::Index i = Eigen::Index(3 * a);
      reaction.segment<3>(i) =
          math::project_onto_cone<double>(Eigen::Vector3d(reaction.segment<3>(i)), problem.friction[Eigen::Index(a)]);
    }
    const double projected_error = natural_map_error(problem, reaction);
    report.converged = report.converged && (projected_error <= params.tolerance || projected_error <= report.error);
    report.error = projected_error;
    report.newton_iterations = report.iterations;
    report.measures.natural_map_error = report.error;
    return report;
  }

 private:
  /// The Jacobian's pattern (W's blocks, all 9 entries, plus the diagonal) and its analysis.
  void prepare(const contact::local_problem& p, Eigen::SparseLU<Eigen::SparseMatrix<double>>& lu) {
    const std::size_t n = p.contact_count();
    rho_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const Eigen::Matrix3d& w = p.delassus.diagonal_block(a);
      const double tangent = w(1, 1) + w(2, 2);
      rho_[a] = {1 / w(0, 0), tangent > 0 ? 2 / tangent : 1 / w(0, 0)};
    }
    double largest = 0;
    for (const Eigen::Matrix3d& b : p.delassus.blocks) largest = std::max(largest, b.cwiseAbs().maxCoeff());
    double rho_max = 0;
    for (const auto& [rn, rt] : rho_) rho_max = std::max({rho_max, rn, rt});
    damping_ = 1e-12 * std::max(1.0, largest * rho_max);
    parts_.clear();
    parts_.reserve(n);
    phi_.resize(Eigen::Index(3 * n));
    u_.resize(Eigen::Index(3 * n));
    assemble_jacobian(p, true);
    lu.analyzePattern(jacobian_);
  }

  /// Φ, A, B at r; returns ψ = ½‖Φ‖².
  double evaluate(const contact::local_problem& p, const Eigen::VectorXd& r) {
    u_ = local_velocity(p, r);
    parts_.clear();
    for (std::size_t a = 0; a < p.contact_count(); ++a) {
      const Eigen::Index i = Eigen::Index(3 * a);
      parts_.emplace_back(r.segment<3>(i), u_.segment<3>(i), p.friction[Eigen::Index(a)], rho_[a].first,
                          rho_[a].second);
      phi_.segment<3>(i) = parts_.back().phi;
    }
    return 0.5 * phi_.squaredNorm();
  }

  /// J + δI = A + B W + δI in W's block pattern (every entry of every block stored, so the
  /// pattern, and its analysis, never change).
  void assemble_jacobian(const contact::local_problem& p, bool pattern_only = false) {
    const contact::block_sparse_matrix& w = p.delassus;
    triplets_.clear();
    for (std::size_t a = 0; a < w.block_count; ++a)
      for (std::size_t k = w.row_start[a]; k < w.row_start[a + 1]; ++k) {
        Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
        if (!pattern_only) {
          block = parts_[a].by_velocity * w.blocks[k];
          if (k == w.diagonal[a]) block += parts_[a].by_reaction + damping_ * Eigen::Matrix3d::Identity();
        }
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            triplets_.emplace_back(int(3 * a) + i, int(3 * w.column[k]) + j, block(i, j));
      }
    jacobian_.resize(Eigen::Index(3 * w.block_count), Eigen::Index(3 * w.block_count));
    jacobian_.setFromTriplets(triplets_.begin(), triplets_.end());
    jacobian_.makeCompressed();
  }

  std::vector<std::pair<double, double>> rho_;  // (ρ_n, ρ_t) per contact
  std::vector<alart_curnier_parts> parts_;
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> jacobian_;
  Eigen::VectorXd phi_, u_;
  double damping_ = 0;
};

}  // namespace moreau::solvers
