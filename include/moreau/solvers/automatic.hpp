// SPDX-License-Identifier: MIT
// NLGS first, and when NLGS is not going to finish, a hand-over to the two solvers that need W
// stored (issue #28). NLGS is the cheapest solver on dense sphere flows but crawls on stiff
// stacks, mass contrasts and redundant contacts.
//
//   NLGS in windows of about stall.window_sweeps sweeps (whole blocks of sweeps_per_check);
//   after each window, the error's rate over it predicts the sweeps still needed to reach the
//   tolerance: no decrease, or more than stall.horizon_sweeps → stalled, hand over:
//     W stored from the step (contact/step_assembly.hpp), or the given local problem;
//     semi-smooth Newton from the current iterate (semismooth_newton.hpp: a few sparse LUs when
//       the active set is nearly right, as on a mass-ratio stack);
//     if it misses fallback.tolerance, ADMM from r = 0 (admm.hpp: robust; NLGS's stalled
//       iterate is a poor start for it, benchmarks/README.md "Hard problems"), then Newton
//       again from ADMM's iterate if ADMM missed it;
//     the best iterate (natural-map error) replaces NLGS's if it is better.
// Until a stall the sweeps and checks are exactly NLGS's (the windows cut the same sequence of
// blocks), so an easy problem gets NLGS's result bit for bit. The report says who finished
// (solve_report::finished_by) and how many ADMM and Newton iterations ran.
//
//   automatic<Criterion, Order>   the world's solver slot (contact_problem, rigid_contact_problem;
//                                 frictionless records never hand over)
//   stored_automatic<Order>       an assembled local_problem (FCLIB files): block NLGS, natural map
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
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
#include <moreau/solvers/semismooth_newton.hpp>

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

  /// Sweeps an error that went from `before` to `now` over `sweeps` sweeps needs to reach
  /// `tolerance` at the same geometric rate (0 when there, infinite when it did not decrease).
  [[nodiscard]] static double predicted_sweeps(double before, double now, int sweeps, double tolerance) noexcept {
    if (!(now > tolerance)) return 0;
    if (!(before > 0) || !std::isfinite(now) || now >= before) return std::numeric_limits<double>::infinity();
    return double(sweeps) * std::log(tolerance / now) / std::log(now / before);
  }

  /// Whether that is beyond the horizon.
  [[nodiscard]] bool stalled(double before, double now, int sweeps, double tolerance) const noexcept {
    return predicted_sweeps(before, now, sweeps, tolerance) > double(horizon_sweeps);
  }

  /// The ADMM iterations a hand-over may spend: about what NLGS would still have needed (an ADMM
  /// iteration costs about one sweep below max_contacts), at least one window, at most the
  /// sweeps left under the cap.
  [[nodiscard]] int budget(double before, double now, int sweeps, double tolerance, int sweeps_left) const noexcept {
    const double predicted = predicted_sweeps(before, now, sweeps, tolerance);
    return int(std::clamp(predicted, double(window_sweeps), double(std::max(sweeps_left, window_sweeps))));
  }
};

/// The solvers a stalled NLGS hands over to, and their settings.
struct fallback_parameters {
  double tolerance = 1e-8;             ///< natural-map error the hand-over aims at (both solvers) [-]
  /// No hand-over above this many contacts: the sparse factors of W grow faster than n, so an
  /// ADMM iteration soon costs many sweeps (benchmarks/README.md); NLGS then runs alone [-]
  std::size_t max_contacts = 1000;
  semismooth_newton::parameters newton_settings{};
  solvers::admm::parameters admm_settings{};
};

namespace detail {
/// Adds the effort of a hand-over part (its iterations, of each family) to a running report.
inline void add_effort(solve_report& total, const solve_report& part) noexcept {
  total.iterations += part.iterations;
  total.admm_iterations += part.admm_iterations;
  total.newton_iterations += part.newton_iterations;
}
}  // namespace detail

/// The hand-over sequence on a stored problem (see the file header).
class fallback_solvers {
 public:
  static void validate(const fallback_parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "fallback tolerance");
    semismooth_newton::validate(p.newton_settings, where);
    admm::validate(p.admm_settings, where);
  }

  /// From `reaction` (NLGS's iterate, natural-map error `error_now`): replaces it by the best
  /// iterate found if that is better. Each solver stops at p.tolerance or when `accept(r)` holds
  /// (the caller's own criterion); ADMM runs at most `admm_budget` iterations. The report:
  /// iterations of each, error and who; finished_by stays gauss_seidel when nothing beat NLGS's
  /// iterate.
  template <class Accept = natural_map_only>
  solve_report run(const contact::local_problem& problem, Eigen::VectorXd& reaction, double error_now,
                   const fallback_parameters& p, int admm_budget, Accept&& accept = {}) {
    semismooth_newton::parameters newton_settings = p.newton_settings;
    admm::parameters admm_settings = p.admm_settings;
    newton_settings.tolerance = admm_settings.tolerance = p.tolerance;
    admm_settings.max_iterations = std::max(1, std::min(admm_settings.max_iterations, admm_budget));
    solve_report out;
    out.error = error_now;
    out.converged = false;
    const auto keep_if_better = [&](const Eigen::VectorXd& candidate, const solve_report& r, solver_family who) {
      detail::add_effort(out, r);
      if (!r.converged && !(r.error < out.error)) return;
      reaction = candidate;
      out.error = r.error;
      out.converged = r.converged;
      out.finished_by = who;
    };
    Eigen::VectorXd trial = reaction;
    keep_if_better(trial, newton_.solve(problem, trial, newton_settings, accept), solver_family::newton);
    if (out.converged) return out;
    trial.resize(0);  // cold
    const solve_report by_admm = admm_.solve(problem, trial, admm_settings, accept);
    keep_if_better(trial, by_admm, solver_family::admm);
    if (out.converged || !std::isfinite(by_admm.error)) return out;
    keep_if_better(trial, newton_.solve(problem, trial, newton_settings, accept), solver_family::newton);
    return out;
  }

 private:
  semismooth_newton newton_{};
  admm admm_{};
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

  /// NLGS's parameters under the same names and with the same defaults (so a configuration that
  /// switches solver keeps its `.solver = {.tolerance = …}`; max_checks caps the whole solve),
  /// then the hand-over rule and the fallback solvers' settings.
  struct parameters {
    using nlgs_parameters = typename gauss_seidel::parameters;
    double tolerance = nlgs_parameters{}.tolerance;             ///< of the criterion [-]
    int sweeps_per_check = nlgs_parameters{}.sweeps_per_check;  ///< k [-]
    int max_checks = nlgs_parameters{}.max_checks;              ///< cap on checks, hand-over included [-]
    double relaxation = nlgs_parameters{}.relaxation;           ///< ω of NLGS [-]
    std::uint64_t seed = nlgs_parameters{}.seed;                ///< of the shuffled order [-]
    bool check_after_first_sweep = nlgs_parameters{}.check_after_first_sweep;  ///< [-]
    local_solve_settings local{};                               ///< NLGS's local solver [-]
    stall_rule stall{};                                         ///< when to hand over
    fallback_parameters fallback{};                             ///< Newton and ADMM

    [[nodiscard]] nlgs_parameters gauss_seidel_parameters() const noexcept {
      return {.tolerance = tolerance, .sweeps_per_check = sweeps_per_check, .max_checks = max_checks,
              .relaxation = relaxation, .seed = seed, .check_after_first_sweep = check_after_first_sweep,
              .local = local};
    }
  };

  static void validate(const parameters& p, std::string_view where) {
    gauss_seidel::validate(p.gauss_seidel_parameters(), where);
    p.stall.validate(where);
    fallback_solvers::validate(p.fallback, where);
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
    typename gauss_seidel::parameters window = params.gauss_seidel_parameters();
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
      if (Problem::record_type::has_tangent && !handed_over && before > 0 &&
          problem.size() <= params.fallback.max_contacts &&
          params.stall.stalled(before, w.error, w.iterations, params.tolerance)) {
        handed_over = true;
        const int budget =
            params.stall.budget(before, w.error, w.iterations, params.tolerance, checks_left * params.sweeps_per_check);
        if (hand_over(problem, params, budget, total)) {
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

  /// The hand-over on the step's stored W from the current impulses; the accumulators follow
  /// the impulses it keeps. Returns whether it changed them.
  using stored_gauss_seidel = block_gauss_seidel<Criterion, solvers::order::fixed>;

  template <class Problem>
  bool hand_over(const Problem& problem, const parameters& params, int admm_budget, solve_report& total) {
    if constexpr (!Problem::record_type::has_tangent) {
      return false;  // frictionless records carry no tangent frame: NLGS only
    } else {
      using T = typename Problem::scalar;
      const contact::local_problem stored = contact::step_local_problem(problem, workspace_);
      Eigen::VectorXd r(Eigen::Index(3 * problem.size()));
      for (std::size_t k = 0; k < problem.size(); ++k)
        for (int i = 0; i < 3; ++i) r[Eigen::Index(3 * k) + i] = double(problem.contacts[k].impulse[i]);
      // The world's own criterion on the stored problem (LMGC90 norms from local solves).
      const typename stored_gauss_seidel::parameters measure_settings{.local = params.local};
      const auto meets_criterion = [&](const Eigen::VectorXd& x) {
        return Criterion::converged(stored_gauss_seidel{}.measure(stored, x, measure_settings), params.tolerance);
      };
      const solve_report f =
          fallback_.run(stored, r, natural_map_error(stored, r), params.fallback, admm_budget, meets_criterion);
      detail::add_effort(total, f);
      if (f.finished_by == solver_family::gauss_seidel) return false;
      for (std::size_t k = 0; k < problem.size(); ++k) {
        auto& c = problem.contacts[k];
        const vec3<T> next = r.segment<3>(Eigen::Index(3 * k)).template cast<T>();
        const vec3<T> dp = next - vec3<T>(c.impulse);
        c.impulse = next;
        problem.apply_impulse(c, dp);
      }
      total.finished_by = f.finished_by;
      return true;
    }
  }

  gauss_seidel gauss_seidel_{};
  fallback_solvers fallback_{};
  contact::step_assembly_workspace<double> workspace_{};
};

/// The same policy on a stored local problem: block NLGS (block_gauss_seidel.hpp) with the
/// natural-map criterion, then the hand-over on the same W.
template <class Order = order::fixed> class stored_automatic {
 public:
  using gauss_seidel = block_gauss_seidel<criteria::natural_map, Order>;

  struct parameters : gauss_seidel::parameters {
    stall_rule stall{};
    fallback_parameters fallback{};  ///< its tolerance is the solve's: set from `tolerance`
  };

  static void validate(const parameters& p, std::string_view where) {
    gauss_seidel::validate(p, where);
    p.stall.validate(where);
    fallback_solvers::validate(p.fallback, where);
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
    bool handed_over = false;
    for (std::uint64_t windows = 0; checks_left > 0; ++windows) {
      window.max_checks = std::min(per_window, checks_left);
      window.seed = params.seed + windows;  // a fresh sequence of shuffles per window
      const solve_report w = gauss_seidel_.solve(problem, reaction, window);
      detail::add_window(total, w);
      total.finished_by = solver_family::gauss_seidel;
      checks_left -= w.checks;
      if (w.converged || checks_left <= 0) break;
      if (!handed_over && before > 0 && problem.contact_count() <= params.fallback.max_contacts &&
          params.stall.stalled(before, w.error, w.iterations, params.tolerance)) {
        handed_over = true;  // once: if it fails, NLGS goes on from the better iterate
        fallback_parameters fallback = params.fallback;
        fallback.tolerance = params.tolerance;
        const solve_report f = fallback_.run(
            problem, reaction, w.error, fallback,
            params.stall.budget(before, w.error, w.iterations, params.tolerance, checks_left * params.sweeps_per_check));
        detail::add_effort(total, f);
        if (f.finished_by != solver_family::gauss_seidel) {
          total.finished_by = f.finished_by;
          total.converged = f.converged;
          total.error = f.error;
          total.measures = gauss_seidel_.measure(problem, reaction, params);
          if (f.converged) break;
        }
        before = -1;
        continue;
      }
      before = w.error;
    }
    return total;
  }

 private:
  gauss_seidel gauss_seidel_{};
  fallback_solvers fallback_{};
};

}  // namespace moreau::solvers
