// SPDX-License-Identifier: MIT
// Nonlinear block Gauss–Seidel on an assembled local problem (local_problem.hpp; Jean 1999;
// LMGC90 nlgs "Stored_Delassus_Loops"; Siconos NSGS): W is stored, so contact α reads its
// block row, b_α = q_α + Σ_{β≠α} W_αβ r_β, and solves the one-contact Coulomb problem
//   K_μ ∋ r ⟂ W_αα r + b + μ‖(W_αα r + b)_T‖e_N ∈ K_μ*
// with a general 3×3 W_αα (polyhedra, FCLIB problems), then r_α ← ω r_new + (1−ω) r_α.
//
// The local solver is solve_one_contact (local_solve.hpp: closed form for an isotropic W_αα,
// Alart–Curnier Newton otherwise, exact enumeration as fallback).
//
//   for each block of k sweeps (k = sweeps_per_check):
//     for α in order (fixed, or a fresh split_mix64 permutation per sweep, or by colour of W's
//       sparsity in a fresh sequence of colours per sweep): local solve, apply
//     check: r¹_α = local solve at the current r, not applied → LMGC90 norms + natural map
//            (with criteria::natural_map only the natural map, one W r, until the last check)
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/core/random.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/concepts.hpp>
#include <moreau/solvers/contact_colouring.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/convergence.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/local_solve.hpp>

namespace moreau::solvers {

/// Block NLGS for local_problem. `Criterion` from solvers/convergence.hpp (criteria::natural_map,
/// qm16, quad, maxm), `Order` from solvers/contact_order.hpp. With order::coloured the contacts
/// are grouped by colour of W's sparsity (delassus_colouring): a colour's local solves read only
/// other colours' reactions, so they run on the threads (OpenMP builds, colours of at least
/// `parallel_minimum` contacts) with the same result for any thread count. The object keeps
/// O(n) workspace, so repeated solves of problems of the same size do not allocate; one object
/// per solve at a time.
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
        if constexpr (is_coloured) {
          moreau::shuffle(colour_sequence_.begin(), colour_sequence_.size(), rng);
          report.threads = std::max(report.threads, sweep_coloured(problem, reaction, params));
        } else {
          sweep_once(problem, reaction, params);
        }
      }
      report.iterations += params.sweeps_per_check;
      const auto t0 = std::chrono::steady_clock::now();
      if constexpr (std::is_same_v<Criterion, criteria::natural_map>) {
        // The natural map alone decides: one product W r per check; the LMGC90 norms (a local
        // solve per contact) are filled in at the last check only.
        report.measures.natural_map_error = natural_map_error(problem, reaction);
        report.converged = Criterion::converged(report.measures, params.tolerance);
        if (report.converged || check + 1 == params.max_checks)
          report.measures = measure_prepared(problem, reaction, params);
      } else {
        report.measures = measure_prepared(problem, reaction, params);
        report.converged = Criterion::converged(report.measures, params.tolerance);
      }
      report.check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++report.checks;
      report.error = Criterion::error(report.measures);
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
    if constexpr (is_coloured) {
      colouring_(n, problem.delassus.row_start, problem.delassus.column);
      colour_sequence_.resize(colouring_.colour_count());
      std::iota(colour_sequence_.begin(), colour_sequence_.end(), std::uint32_t(0));
    }
  }

  /// b_α = q_α + Σ_{β≠α} W_αβ r_β.
  static Eigen::Vector3d off_diagonal_load(const local_problem& problem, const Eigen::VectorXd& r, std::size_t a) {
    const block_sparse_matrix& w = problem.delassus;
    Eigen::Vector3d b = problem.free_velocity.segment<3>(Eigen::Index(3 * a));
    for (std::size_t k = w.row_start[a]; k < w.row_start[a + 1]; ++k)
      if (k != w.diagonal[a]) b.noalias() += w.blocks[k] * r.segment<3>(Eigen::Index(3 * w.column[k]));
    return b;
  }

  /// r_α ← ω × (the local solution at the other contacts' current r) + (1 − ω) r_α.
  static void solve_contact(const local_problem& problem, Eigen::VectorXd& r, const parameters& params, std::size_t a) {
    const double omega = params.relaxation;
    const Eigen::Index i = Eigen::Index(3 * a);
    const Eigen::Vector3d b = off_diagonal_load(problem, r, a);
    const Eigen::Vector3d old = r.segment<3>(i);
    const Eigen::Vector3d fresh =
        solve_one_contact(problem.delassus.diagonal_block(a), b, problem.friction[Eigen::Index(a)], old, params.local)
            .reaction;
    Eigen::Vector3d next = omega == 1.0 ? fresh : Eigen::Vector3d(omega * fresh + (1 - omega) * old);
    // ω > 1 extrapolates past the local solution and can leave K_μ: projected SOR.
    if (omega > 1.0) next = math::project_onto_cone(vec3<double>(next), problem.friction[Eigen::Index(a)]);
    r.segment<3>(i) = next;
  }

  void sweep_once(const local_problem& problem, Eigen::VectorXd& r, const parameters& params) const {
    for (const std::size_t a : order_) solve_contact(problem, r, params, a);
  }

  // Returns the largest thread team that swept a colour.
  int sweep_coloured(const local_problem& problem, Eigen::VectorXd& r, const parameters& params) const {
    const auto contacts = colouring_.order();
    const auto start = colouring_.group_start();
    int team = 1;
    for (const std::uint32_t c : colour_sequence_) {
      const std::ptrdiff_t first = std::ptrdiff_t(start[c]), last = std::ptrdiff_t(start[c + 1]);
      MOREAU_OMP(parallel if (last - first >= std::ptrdiff_t(parallel_minimum)))
      {
        MOREAU_OMP(single nowait)
        team = std::max(team, team_size());
        MOREAU_OMP(for schedule(static))
        for (std::ptrdiff_t k = first; k < last; ++k) solve_contact(problem, r, params, contacts[std::size_t(k)]);
      }
    }
    return team;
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

  static constexpr bool is_coloured = solvers::order::is_coloured_v<Order>;
  struct no_colouring {};

  std::vector<std::size_t> order_;
  Eigen::VectorXd solved_;
  std::conditional_t<is_coloured, solvers::order::delassus_colouring, no_colouring> colouring_;
  std::vector<std::uint32_t> colour_sequence_;  // the colours in this sweep's order
};

}  // namespace moreau::solvers
