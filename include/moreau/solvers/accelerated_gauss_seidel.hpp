// SPDX-License-Identifier: MIT
// NLGS with Anderson acceleration, a `solver` policy for worlds with polyhedra (general W_αα):
// the sweep is a fixed-point map G on the impulses, and after each sweep the last m differences of
// its residual f = G(x) − x and of its output G(x) give the extrapolated iterate (type II,
// Walker & Ni, SIAM J. Numer. Anal. 49, 2011)
//   x⁺ = G(x) − ΔG γ,   γ = argmin ‖f − ΔF γ‖,
// projected contact by contact on its friction cone, the velocity accumulators updated with the
// change. The history restarts when ‖f‖ grows: a change of contact status (open, sticking,
// sliding) makes the secant information stale. The sweep before a check is never replaced, so
// the iterate checked and returned is a sweep's output, each contact solved against the others.
// Why: a frictional column flowing in a tube (the polyhedral jet's sample settling) converges
// linearly under NLGS at a rate close to 1 (QM/16 error near 1e-3 for a thousand sweeps); the
// extrapolation takes out that slow mode (benchmarks/README.md, "Polyhedral settling").
// The sweeps, the local solves and the checks are nonlinear_gauss_seidel's; the criterion holds at
// the end exactly as without acceleration, so the policy changes the cost, not the stopping rule.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Cholesky>

#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

namespace moreau::solvers {

/// The secant history of the accelerated sweeps of one solve.
class anderson_history {
 public:
  static constexpr int max_depth = 50;  ///< the least-squares system lives on the stack up to this
  /// Forgets the history (a new problem: start of a solve).
  void reset(int depth, int period, std::size_t contacts) {
    depth_ = depth;
    period_ = period;
    phase_ = 0;
    count_ = next_ = 0;
    has_previous_ = false;
    const Eigen::Index d = Eigen::Index(3 * contacts);
    if (df_.rows() != d || df_.cols() != depth) {
      df_.resize(d, depth);
      dg_.resize(d, depth);
    }
    gram_.resize(depth, depth);
    x_.resize(d);
    g_.resize(d);
    f_.resize(d);
    f_previous_.resize(d);
    g_previous_.resize(d);
    correction_.resize(d);
  }

  /// Remembers the impulses the sweep starts from.
  template <std::floating_point T> void before_sweep(const contact::rigid_contact_problem<T>& problem) {
    if (phase_ != 0) return;
    for (std::size_t k = 0; k < problem.size(); ++k)
      x_.segment<3>(3 * Eigen::Index(k)) = problem.contacts[k].impulse.template cast<double>();
  }

  /// After the sweep: updates the history and, when `may_replace`, replaces the impulses by the
  /// extrapolated ones.
  template <std::floating_point T>
  void after_sweep(const contact::rigid_contact_problem<T>& problem, bool may_replace) {
    if (++phase_ < period_) return;
    phase_ = 0;
    const std::size_t n = problem.size();
    for (std::size_t k = 0; k < n; ++k)
      g_.segment<3>(3 * Eigen::Index(k)) = problem.contacts[k].impulse.template cast<double>();
    f_ = g_ - x_;
    const double norm = f_.squaredNorm();
    if (has_previous_) {
      if (norm > previous_norm_) {
        count_ = next_ = 0;  // no progress: stale secants
      } else {
        const int c = next_;
        df_.col(c) = f_ - f_previous_;
        dg_.col(c) = g_ - g_previous_;
        for (int j = 0; j < std::max(count_, c + 1); ++j) gram_(c, j) = gram_(j, c) = df_.col(c).dot(df_.col(j));
        count_ = std::min(count_ + 1, depth_);
        next_ = (next_ + 1) % depth_;
      }
    }
    f_previous_.swap(f_);
    g_previous_ = g_;
    previous_norm_ = norm;
    has_previous_ = true;
    if (count_ == 0 || !may_replace) return;
    const int m = count_;
    // The m × m least-squares system on the stack (m ≤ 50), the products into kept vectors: no
    // allocation per sweep.
    small_vector rhs(m);
    rhs.noalias() = df_.leftCols(m).transpose() * f_previous_;
    small_matrix a = gram_.topLeftCorner(m, m);
    // A tiny Tikhonov term: nearly collinear secants late in a solve make the Gram matrix singular.
    a.diagonal().array() += 1e-10 * a.diagonal().maxCoeff() + 1e-300;
    const small_vector gamma = a.ldlt().solve(rhs);
    correction_.noalias() = dg_.leftCols(m) * gamma;
    x_ = g_ - correction_;
    for (std::size_t k = 0; k < n; ++k) {
      auto& c = problem.contacts[k];
      const vec3<T> p =
          math::project_onto_cone<double>(x_.segment<3>(3 * Eigen::Index(k)), double(c.friction)).template cast<T>();
      const vec3<T> dp = p - c.impulse;
      c.impulse = p;
      problem.apply_impulse(c, dp);
    }
  }

 private:
  using small_vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_depth, 1>;
  using small_matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_depth, max_depth>;
  int depth_ = 0, period_ = 1, phase_ = 0, count_ = 0, next_ = 0;
  bool has_previous_ = false;
  double previous_norm_ = 0;
  Eigen::MatrixXd df_, dg_, gram_;
  Eigen::VectorXd x_, g_, f_, f_previous_, g_previous_, correction_;
};

template <class Criterion = criteria::qm16, class Order = order::shuffled> class accelerated_gauss_seidel {
 public:
  using gauss_seidel = nonlinear_gauss_seidel<Criterion, Order>;
  using criterion = Criterion;
  using order = Order;

  /// NLGS's parameters under the same names and defaults, then the history's depth.
  struct parameters {
    using nlgs_parameters = typename gauss_seidel::parameters;
    double tolerance = nlgs_parameters{}.tolerance;                            ///< of the criterion [-]
    int sweeps_per_check = nlgs_parameters{}.sweeps_per_check;                 ///< k [-]
    int max_checks = nlgs_parameters{}.max_checks;                             ///< cap on checks [-]
    double relaxation = nlgs_parameters{}.relaxation;                          ///< ω of NLGS [-]
    std::uint64_t seed = nlgs_parameters{}.seed;                               ///< of the shuffled order [-]
    bool check_after_first_sweep = nlgs_parameters{}.check_after_first_sweep;  ///< [-]
    local_solve_settings local{};                                              ///< NLGS's local solver [-]
    int depth = 3;   ///< m, secant pairs kept (benchmarks/README.md) [-]
    int period = 1;  ///< sweeps per extrapolation: the map extrapolated is `period` sweeps (benchmarks/README.md) [-]

    [[nodiscard]] nlgs_parameters gauss_seidel_parameters() const noexcept {
      return {.tolerance = tolerance,
              .sweeps_per_check = sweeps_per_check,
              .max_checks = max_checks,
              .relaxation = relaxation,
              .seed = seed,
              .check_after_first_sweep = check_after_first_sweep,
              .local = local};
    }
  };

  static void validate(const parameters& p, std::string_view where) {
    gauss_seidel::validate(p.gauss_seidel_parameters(), where);
    require(p.depth >= 1 && p.depth <= anderson_history::max_depth, where,
            "solver depth (Anderson history) must lie in [1, 50]", p.depth);
    require(p.period >= 1 && p.period <= 1000, where, "solver period must lie in [1, 1000]", p.period);
  }

  template <std::floating_point T>
  solve_report solve(const contact::rigid_contact_problem<T>& problem, const parameters& params) {
    history_.reset(params.depth, params.period, problem.size());
    return gauss_seidel_.solve(problem, params.gauss_seidel_parameters(), history_);
  }

 private:
  gauss_seidel gauss_seidel_{};
  anderson_history history_{};
};

}  // namespace moreau::solvers
