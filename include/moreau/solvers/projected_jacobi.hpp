// SPDX-License-Identifier: MIT
// Projected (block) Jacobi for the contact problem of one step: every contact solves its
// local problem from the same previous iterate, then all updates are applied at once,
//   p^{k+1}_α = (1−ω) p^k_α + ω LocalSolve(b_α(p^k)),   v += M⁻¹ Σ_α H_α Δp_α,
// so a sweep is data-parallel (no ordering, bitwise independent of thread count). Jacobi
// converges only with under-relaxation when contacts share bodies: ω ≲ 1/(contacts per
// body) in dense packings (default 0.2). Same criteria, checks and report as Gauss–Seidel.
#pragma once

#include <string_view>
#include <type_traits>
#include <vector>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/core/error.hpp>
#include <moreau/solvers/concepts.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/convergence.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

namespace moreau::solvers {

template <class Criterion = criteria::qm16> class projected_jacobi {
 public:
  using criterion = Criterion;
  using order = order::fixed;  // the order of a Jacobi sweep does not matter

  struct parameters {
    double tolerance = 1.666e-4;  ///< threshold of the criterion [-]
    int sweeps_per_check = 50;    ///< sweeps between two checks [-]
    int max_checks = 200;         ///< cap on checks [-]
    double relaxation = 0.2;      ///< ω ∈ (0, 1]: needed < 1 for convergence in dense packings [-]
    std::uint64_t seed = 1;       ///< unused (no ordering); kept so configs can swap solvers [-]
  };

  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "solver tolerance");
    require(p.sweeps_per_check >= 1, where, "solver sweeps_per_check must be >= 1", p.sweeps_per_check);
    require(p.max_checks >= 1, where, "solver max_checks must be >= 1", p.max_checks);
    require(p.relaxation > 0.0 && p.relaxation <= 1.0, where, "Jacobi relaxation must lie in (0, 1]", p.relaxation);
  }

  template <class Record>
  solve_report solve(const contact::contact_problem<Record>& problem, const parameters& params) {
    solve_report report;
    if (problem.size() == 0) return report;
    using T = typename contact::contact_problem<Record>::scalar;
    using impulse = typename Record::impulse_type;
    static_assert(std::is_same_v<T, double>, "moreau::solvers::projected_jacobi: double scalars only");
    auto& next = scratch<impulse>();
    next.resize(problem.size());
    const T omega = T(params.relaxation);
    for (int block = 0; block < params.max_checks; ++block) {
      for (int sweep = 0; sweep < params.sweeps_per_check; ++sweep) {
        for (std::size_t k = 0; k < problem.size(); ++k) {
          const Record& c = problem.contacts[k];
          next[k] = omega * local_solution(c, problem.local_velocity(c)) + (T(1) - omega) * c.impulse;
        }
        for (std::size_t k = 0; k < problem.size(); ++k) {
          Record& c = problem.contacts[k];
          const impulse dp = next[k] - c.impulse;
          c.impulse = next[k];
          problem.apply_impulse(c, dp);
        }
      }
      report.iterations += params.sweeps_per_check;
      if (nonlinear_gauss_seidel<Criterion>::check(problem, params.tolerance, report)) break;
    }
    return report;
  }

 private:
  // The iterate buffer, reused from step to step (no allocation once warmed up).
  template <class Impulse> std::vector<Impulse>& scratch() {
    if constexpr (std::is_arithmetic_v<Impulse>) return scalar_buffer_; else return vector_buffer_;
  }
  std::vector<double> scalar_buffer_;
  std::vector<vec3<double>> vector_buffer_;
};

}  // namespace moreau::solvers
