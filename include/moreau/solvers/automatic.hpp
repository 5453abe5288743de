// SPDX-License-Identifier: MIT
// NLGS first, ADMM when NLGS is not going to finish (issue #28). NLGS is the cheapest solver on
// dense sphere flows but crawls on stiff stacks, mass contrasts and redundant contacts, where
// ADMM (admm.hpp) converges at a rate set by the spread of W, not by its diagonal dominance.
//
//   NLGS in windows of about stall_window_sweeps sweeps (whole blocks of sweeps_per_check);
//   after each window, the error's rate over it predicts the sweeps still needed to reach the
//   tolerance: no decrease, or more than stall_horizon_sweeps → stalled:
//     W stored from the step (contact/step_assembly.hpp, or the given local problem),
//     ADMM from the current iterate to fallback.tolerance (natural map), kept if it lowered
//     the natural-map error, then one check; NLGS goes on from there if the criterion still fails.
// Until a stall the sweeps and checks are exactly NLGS's (the windows cut the same sequence of
// blocks), so an easy problem gets NLGS's result bit for bit. The report says who finished
// (solve_report::finished_by) and how many ADMM iterations ran.
//
//   automatic<Criterion, Order>        the world's solver slot (contact_problem, rigid_contact_problem)
//   stored_automatic<Order>            an assembled local_problem (FCLIB files): block NLGS, natural map
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include <moreau/contact/local_problem.hpp>
#include <moreau/contact/step_assembly.hpp>
#include <moreau/core/error.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

namespace moreau::solvers {

/// When to hand over: the settings shared by both automatic solvers.
struct stall_rule {
  int window_sweeps = 100;    ///< sweeps between two looks at the rate (rounded to whole checks) [-]
  int horizon_sweeps = 500;   ///< predicted sweeps to the tolerance beyond which NLGS hands over [-]

  void validate(std::string_view where) const {
    require(window_sweeps >= 1, where, "stall window_sweeps must be >= 1", window_sweeps);
    require(horizon_sweeps >= 1, where, "stall horizon_sweeps must be >= 1", horizon_sweeps);
  }

  /// Checks per window for blocks of `sweeps_per_check` sweeps.
  [[nodiscard]] int window_checks(int sweeps_per_check) const noexcept {
    return std::max(1, window_sweeps / std::max(1, sweeps_per_check));
  }

  /// Whether an error that went from `before` to `now` over `sweeps` sweeps needs more than the
  /// horizon to reach `tolerance` at the same geometric rate.
  [[nodiscard]] bool stalled(double before, double now, int sweeps, double tolerance) const noexcept {
    if (!(now > tolerance)) return false;
    if (!(before > 0) || !std::isfinite(now) || now >= before) return true;
    const double sweeps_needed = double(sweeps) * std::log(tolerance / now) / std::log(now / before);
    return sweeps_needed > double(horizon_sweeps);
  }
};

namespace detail {
/// Adds a window's report to the running one: effort summed, the state of its last check.
inline void add_window(solve_report& total, const solve_report& window) noexcept {
  total.iterations += window.iterations;
  total.checks += window.checks;
  total.check_seconds += window.check_seconds;
  total.converged = window.converged;
  total.error = window.error;
  total.measures = window.measures;
}
}  // namespace detail

template <class Criterion = criteria::qm16, class Order = order::shuffled> class automatic {
 public:
  using gauss_seidel = nonlinear_gauss_seidel<Criterion, Order>;
  using criterion = Criterion;
  using order = Order;

  /// NLGS's parameters (tolerance, sweeps_per_check, max_checks: the caps of the whole solve),
  /// the hand-over rule and ADMM's.
  struct parameters : gauss_seidel::parameters {
    stall_rule stall{};
    admm::parameters fallback{.tolerance = 1e-8};
  };

  static void validate(const parameters& p, std::string_view where) {
    gauss_seidel::validate(p, where);
    p.stall.validate(where);
    admm::validate(p.fallback, where);
  }

  template <class Problem> solve_report solve(const Problem& problem, const parameters& params) {
    return run(problem, params, [&](const typename gauss_seidel::parameters& window) {
      return gauss_seidel_.solve(problem, window);
    }, [&] { return measure(problem, params); });
  }

  /// With a visit at every check (nonlinear_gauss_seidel::no_visit), sphere problems only.
  template <class Problem, class Visit> solve_report solve(const Problem& problem, const parameters& params, Visit&& visit) {
    return run(problem, params, [&](const typename gauss_seidel::parameters& window) {
      return gauss_seidel_.solve(problem, window, visit);
    }, [&] { return gauss_seidel::measure(problem, visit); });
  }

 private:
  template <class Problem> static convergence_measures measure(const Problem& problem, const parameters& params) {
    if constexpr (requires { gauss_seidel::measure(problem, params.local); })
      return gauss_seidel::measure(problem, params.local);
    else
      return gauss_seidel::measure(problem);
  }

  template <class Problem, class Sweeps, class Measure>
  solve_report run(const Problem& problem, const parameters& params, Sweeps&& sweeps, Measure&& measure_now) {
    solve_report total;
    if (problem.size() == 0) return total;
    typename gauss_seidel::parameters window = params;
    const int per_window = params.stall.window_checks(params.sweeps_per_check);
    int checks_left = params.max_checks;
    bool first = true, handed_over = false;
    double before = -1;
    while (checks_left > 0) {
      window.max_checks = std::min(per_window, checks_left);
      window.check_after_first_sweep = first && params.check_after_first_sweep;
      const solve_report w = sweeps(window);
      detail::add_window(total, w);
      total.finished_by = solver_family::gauss_seidel;
      checks_left -= w.checks;
      if (w.converged || checks_left <= 0) break;
      if (!handed_over && before > 0 && params.stall.stalled(before, w.error, w.iterations, params.tolerance)) {
        handed_over = true;
        if (hand_over(problem, params, total)) {
          --checks_left;
          if (gauss_seidel::timed_check(measure_now, params.tolerance, total)) break;
        }
        first = true;  // the next window checks after one sweep: ADMM may have nearly solved it
        before = -1;
        continue;
      }
      before = w.error;
      first = false;
    }
    return total;
  }

  /// ADMM on the step's stored W from the current impulses; applied if it lowered the
  /// natural-map error. Returns whether it was applied.
  template <class Problem> bool hand_over(const Problem& problem, const parameters& params, solve_report& total) {
    using T = typename Problem::scalar;
    const contact::local_problem stored = contact::step_local_problem(problem, workspace_);
    Eigen::VectorXd r(Eigen::Index(3 * problem.size()));
    for (std::size_t k = 0; k < problem.size(); ++k)
      for (int i = 0; i < 3; ++i) r[Eigen::Index(3 * k) + i] = double(problem.contacts[k].impulse[i]);
    const double error_before = natural_map_error(stored, r);
    Eigen::VectorXd solved = r;
    const solve_report a = admm_.solve(stored, solved, params.fallback);
    total.iterations += a.iterations;
    total.admm_iterations += a.iterations;
    if (!(a.error < error_before)) return false;
    for (std::size_t k = 0; k < problem.size(); ++k) {
      auto& c = problem.contacts[k];
      const vec3<T> next = solved.segment<3>(Eigen::Index(3 * k)).template cast<T>();
      const vec3<T> dp = next - vec3<T>(c.impulse);
      c.impulse = next;
      problem.apply_impulse(c, dp);
    }
    total.finished_by = solver_family::admm;
    return true;
  }

  gauss_seidel gauss_seidel_{};
  admm admm_{};
  contact::step_assembly_workspace<double> workspace_{};
};

/// The same policy on a stored local problem: block NLGS (block_gauss_seidel.hpp) with the
/// natural-map criterion, then ADMM on the same W.
template <class Order = order::fixed> class stored_automatic {
 public:
  using gauss_seidel = block_gauss_seidel<criteria::natural_map, Order>;

  struct parameters : gauss_seidel::parameters {
    stall_rule stall{};
    admm::parameters fallback{};  ///< its tolerance is the solve's: set from `tolerance`
  };

  static void validate(const parameters& p, std::string_view where) {
    gauss_seidel::validate(p, where);
    p.stall.validate(where);
  }

  solve_report solve(const contact::local_problem& problem, Eigen::VectorXd& reaction, const parameters& params) {
    constexpr std::string_view where = "moreau::solvers::stored_automatic::solve";
    validate(params, where);
    solve_report total;
    if (problem.contact_count() == 0) {
      reaction.setZero(0);
      return total;
    }
    typename gauss_seidel::parameters window = params;
    const int per_window = params.stall.window_checks(params.sweeps_per_check);
    int checks_left = params.max_checks;
    double before = -1;
    for (std::uint64_t windows = 0; checks_left > 0; ++windows) {
      window.max_checks = std::min(per_window, checks_left);
      window.seed = params.seed + windows;  // a fresh sequence of shuffles per window
      const solve_report w = gauss_seidel_.solve(problem, reaction, window);
      detail::add_window(total, w);
      checks_left -= w.checks;
      if (w.converged || checks_left <= 0) break;
      if (before > 0 && params.stall.stalled(before, w.error, w.iterations, params.tolerance)) {
        admm::parameters fallback = params.fallback;
        fallback.tolerance = params.tolerance;
        Eigen::VectorXd solved = reaction;
        const solve_report a = admm_.solve(problem, solved, fallback);
        total.iterations += a.iterations;
        total.admm_iterations += a.iterations;
        if (a.error < w.error) {
          reaction = solved;
          total.finished_by = solver_family::admm;
          total.converged = a.converged;
          total.error = a.error;
          total.measures = gauss_seidel_.measure(problem, reaction, params);
        }
        break;
      }
      before = w.error;
    }
    return total;
  }

 private:
  gauss_seidel gauss_seidel_{};
  admm admm_{};
};

}  // namespace moreau::solvers
