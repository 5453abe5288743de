// SPDX-License-Identifier: MIT
// Nonlinear (projected, block) Gauss–Seidel for the frictional contact problem of one step
// (MODEL.md eq. 1, §4.3; Jean 1999; LMGC90 nlgs). Matrix-free: contact α reads its bodies'
// velocity accumulators, so b_α = u_α − W_αα p_α,old (+ bias) holds the other contacts'
// current impulses, solves its local problem exactly (local_solve.hpp) and pushes
// Δp_α back with M⁻¹ H_α:
//
//   for each block of k sweeps (the first block is 1 sweep): k = sweeps_per_check
//     for α in order:  p_α ← (1−ω) p_α + ω LocalSolve(b_α);  v += M⁻¹ H_α Δp_α
//     check: for every α, without applying, r⁰ = p_α, r¹ = LocalSolve(b_α) → LMGC90 norms,
//            and the natural-map residual at r⁰ → stop when the criterion holds
//
// A check costs about one sweep, so with k = 50 it is ~2 % of the solver time (reported).
// A check can also show each contact's local velocity to the caller (solve(…, visit)); the
// last check sees the solved state, and the world takes its end-of-step pass there.
// Warm start comes from the caller: p_α enters with the previous step's impulse.
//
// The same sweep runs on a rigid_contact_problem (polyhedra, general W_αα): there the local
// solve is the exact closed form for records flagged isotropic and solve_one_contact (general
// 3×3 W_αα, Alart–Curnier Newton with an exact fallback) for the others, and the checks measure
// the LMGC90 norms with the full W_αα.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/solvers/concepts.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/convergence.hpp>
#include <moreau/solvers/lmgc90_norms.hpp>
#include <moreau/solvers/local_solve.hpp>

namespace moreau::solvers {

template <class Criterion = criteria::qm16, class Order = order::shuffled> struct nonlinear_gauss_seidel {
  using criterion = Criterion;
  using order = Order;

  struct parameters {
    double tolerance = 1.666e-4;  ///< threshold of the criterion; smaller = more sweeps [-]
    int sweeps_per_check = 50;    ///< k: sweeps between two checks; larger = cheaper checks, coarser stop [-]
    int max_checks = 200;         ///< cap on checks: at most k·max_checks sweeps per step [-]
    double relaxation = 1.0;      ///< ω ∈ (0, 2): over/under-relaxation of each local update [-]
    std::uint64_t seed = 1;       ///< seed of the shuffled order [-]
    /// Also check after the first sweep: a warm start that is already converged (a plug in
    /// flight, a pile at rest) then costs 1 sweep + 1 check instead of k sweeps + 1 check.
    bool check_after_first_sweep = true;
    /// Local solver for contacts whose W_αα is not diagonal-isotropic (polyhedra) [-]
    local_solve_settings local{};
  };

  static void validate(const parameters& p, std::string_view where) {
    require_positive(p.tolerance, where, "solver tolerance");
    require(p.sweeps_per_check >= 1, where, "solver sweeps_per_check must be >= 1", p.sweeps_per_check);
    require(p.max_checks >= 1, where, "solver max_checks must be >= 1", p.max_checks);
    require(p.relaxation > 0.0 && p.relaxation < 2.0, where, "solver relaxation must lie in (0, 2)", p.relaxation);
    require_positive(p.local.tolerance, where, "local solver tolerance");
    require(p.local.max_iterations >= 1, where, "local solver max_iterations must be >= 1", p.local.max_iterations);
  }

  /// What a check shows its caller: `visit(k, u)` for every contact k, in ascending k, at every
  /// check, with u = H_αᵀ v (no bias) at the impulses checked. The last check is the last thing
  /// solve() does, so once it returns, the last visit of each k saw the solved velocities: the
  /// world takes the interpenetration and the warm-start memory there instead of in one more
  /// pass over the records (55 MB at 1e5 bodies). The default visits nothing.
  struct no_visit {
    template <class U> constexpr void operator()(std::size_t, const U&) const noexcept {}
  };

  template <class Record>
  solve_report solve(const contact::contact_problem<Record>& problem, const parameters& params) const {
    return solve(problem, params, no_visit{});
  }

  template <class Record, class Visit>
  solve_report solve(const contact::contact_problem<Record>& problem, const parameters& params, Visit&& visit) const {
    if constexpr (solvers::order::is_coloured_v<Order>) {
      static_assert(std::is_same_v<std::remove_cvref_t<Visit>, no_visit>,
                    "moreau::solvers::nonlinear_gauss_seidel: a coloured solve checks in parallel and visits nothing");
      return solve_coloured(problem, params);
    }
    solve_report report;
    if (problem.size() == 0) return report;
    using T = typename contact::contact_problem<Record>::scalar;
    const T omega = T(params.relaxation);
    for (int block = 0; block < params.max_checks; ++block) {
      const int sweeps = block == 0 && params.check_after_first_sweep ? 1 : params.sweeps_per_check;
      for (int sweep = 0; sweep < sweeps; ++sweep) {
        if (omega == T(1))
          sweep_once<false>(problem, omega);
        else
          sweep_once<true>(problem, omega);
      }
      report.iterations += sweeps;
      if (timed_check([&] { return measure(problem, visit); }, params.tolerance, report)) break;
    }
    return report;
  }

  /// One convergence check: measures at the current impulses, the criterion, its cost.
  /// Returns whether the criterion holds. Shared by the Jacobi solver.
  template <class Record>
  static bool check(const contact::contact_problem<Record>& problem, double tolerance, solve_report& report) {
    return timed_check([&] { return measure(problem); }, tolerance, report);
  }

  /// A check from `measure()` (the measures at the current impulses): its cost, the criterion.
  template <class Measure> static bool timed_check(Measure&& measure_now, double tolerance, solve_report& report) {
    const auto t0 = std::chrono::steady_clock::now();
    report.measures = measure_now();
    report.check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++report.checks;
    report.error = Criterion::error(report.measures);
    report.converged = Criterion::converged(report.measures, tolerance);
    return report.converged;
  }

  /// Both families of convergence measures at the current impulses, without changing them.
  template <class Record> static convergence_measures measure(const contact::contact_problem<Record>& problem) {
    return measure(problem, no_visit{});
  }

  /// The same, showing each contact's local velocity to `visit` (see no_visit).
  template <class Record, class Visit>
  static convergence_measures measure(const contact::contact_problem<Record>& problem, Visit&& visit) {
    measure_sums sums;
    for (std::size_t k = 0; k < problem.size(); ++k) add_measures(problem, k, visit, sums);
    return finish_measures(problem, sums);
  }

  /// The sums a check accumulates contact by contact; merge() adds a later range's.
  struct measure_sums {
    lmgc90_norm_sums norms;
    double f = 0, q = 0, r = 0, u = 0;
    void merge(const measure_sums& o) noexcept {
      norms.merge(o.norms);
      f += o.f;
      q += o.q;
      r += o.r;
      u += o.u;
    }
  };

  template <class Record, class Visit>
  MOREAU_FORCE_INLINE static void add_measures(const contact::contact_problem<Record>& problem, std::size_t k,
                                               Visit&& visit, measure_sums& s) {
    using T = typename contact::contact_problem<Record>::scalar;
    const bool q_summed = problem.free_velocity_squared_sum >= 0;
    const Record& c = problem.contacts[k];
    const auto u = problem.local_velocity(c);
    visit(k, u);
    const auto r0 = c.impulse;
    if (!q_summed) s.q += double(square(problem.free_velocity[k]));
    // Unloaded and not closing (as in sweep_once): r¹ = r⁰ = 0 adds nothing to the LMGC90
    // sums, and the natural map is 0 (r⁰ − Π(−u − μ‖u_T‖e_N) with u_n ≥ 0 lies in the polar
    // cone); only ‖u‖ counts.
    if (is_zero(r0) && normal_of(u) + c.bias >= T(0)) {
      auto u_open = u;
      normal_of(u_open) += c.bias;
      s.u += double(square(u_open));
      return;
    }
    const auto r1 = local_solution(c, u);
    // W = diag(w_n, w_t, w_t): Wr⁰, Wr¹ from one diagonal (2 divisions).
    const auto w = contact::delassus_diagonal(c);
    s.norms.add(r0, r1, decltype(r0)(scale(w, r0)), decltype(r0)(scale(w, r1)));

    // Natural map (Siconos fc3d_compute_error): u_full = W r + q = H^T v + bias e_N.
    auto u_full = u;
    normal_of(u_full) += c.bias;
    if constexpr (Record::has_tangent) {
      const T mu = c.tangent.friction;
      vec3<T> shifted = r0 - u_full;
      shifted[0] -= mu * std::sqrt(u_full[1] * u_full[1] + u_full[2] * u_full[2]);
      const vec3<T> f = r0 - math::project_onto_cone(shifted, mu);
      s.f += double(f.squaredNorm());
    } else {
      const T f = r0 - std::max(T(0), r0 - u_full);
      s.f += double(f * f);
    }
    s.r += double(square(r0));
    s.u += double(square(u_full));
  }

  template <class Record>
  static convergence_measures finish_measures(const contact::contact_problem<Record>& problem, const measure_sums& s) {
    const double sum_q = problem.free_velocity_squared_sum >= 0 ? problem.free_velocity_squared_sum : s.q;
    return finish_measures(s.norms, s.f, sum_q, s.r, s.u, problem.size());
  }

  /// The measures from their sums over n contacts: LMGC90's norms and the natural map relative
  /// to max(‖q‖, ‖r‖, ‖u‖) (Siconos fc3d_compute_error).
  static convergence_measures finish_measures(const lmgc90_norm_sums& sums, double sum_f, double sum_q, double sum_r,
                                              double sum_u, std::size_t n) {
    convergence_measures m;
    // LMGC90's norms are relative to the reactions themselves; when the velocity change the
    // reactions make, QuadWR, is below 1e-10 of the RMS free velocity (a plug in free flight,
    // a released sample) they only measure round-off, and the problem is solved as it stands.
    const double q_rms2 = sum_q / double(n);
    sums.finish(m, sums.sum_wrwr / double(std::max<std::size_t>(sums.loaded, 1)) <= 1e-20 * q_rms2);
    const double norm_scale = std::sqrt(std::max({sum_q, sum_r, sum_u}));
    m.natural_map_error =
        norm_scale > std::numeric_limits<double>::epsilon() ? std::sqrt(sum_f) / norm_scale : std::sqrt(sum_f);
    return m;
  }

  /// What happens around each sweep of a general problem: nothing, or an acceleration that
  /// reads the impulses before the sweep and may replace them after it, except after the last
  /// sweep before a check (`may_replace` false), so that what is checked and returned is always
  /// a sweep's output (accelerated_gauss_seidel.hpp).
  struct plain_sweeps {
    template <class Problem> constexpr void before_sweep(const Problem&) const noexcept {}
    template <class Problem> constexpr void after_sweep(const Problem&, bool) const noexcept {}
  };

  /// The sweep on a problem with general W_αα (rigid_contact_problem.hpp), same stopping rule.
  template <std::floating_point T, class Sweeps = plain_sweeps>
  solve_report solve(const contact::rigid_contact_problem<T>& problem, const parameters& params,
                     Sweeps&& around = {}) const {
    solve_report report;
    if (problem.size() == 0) return report;
    const T omega = T(params.relaxation);
    for (int block = 0; block < params.max_checks; ++block) {
      const int sweeps = block == 0 && params.check_after_first_sweep ? 1 : params.sweeps_per_check;
      for (int sweep = 0; sweep < sweeps; ++sweep) {
        around.before_sweep(problem);
        for (auto& c : problem.contacts) {
          const vec3<T> u = problem.local_velocity(c);
          // Unloaded and not closing: r = 0 solves it and Δp = 0 (as in update_contact), so the
          // local solve and the update are skipped; the same numbers up to the sign of zero.
          if (is_unloaded_opening(c, u)) continue;
          vec3<T> p = local_solution(c, u, params.local);
          if (omega != T(1)) p = relaxed(p, c.impulse, omega, c.friction);
          const vec3<T> dp = p - c.impulse;
          c.impulse = p;
          problem.apply_impulse(c, dp);
        }
        around.after_sweep(problem, sweep + 1 < sweeps);
      }
      report.iterations += sweeps;
      if (timed_check([&] { return measure(problem, params.local); }, params.tolerance, report)) break;
    }
    return report;
  }

  /// LMGC90 norms with the full W_αα and the natural map, at the current impulses.
  template <std::floating_point T>
  static convergence_measures measure(const contact::rigid_contact_problem<T>& problem,
                                      const local_solve_settings& settings) {
    lmgc90_norm_sums sums;
    double sum_f = 0, sum_q = 0, sum_r = 0, sum_u = 0;
    for (std::size_t k = 0; k < problem.size(); ++k) {
      const auto& c = problem.contacts[k];
      const vec3<T> u = problem.local_velocity(c);
      sum_q += double(problem.free_velocity[k].squaredNorm());
      if (is_unloaded_opening(c, u)) {  // r⁰ = r¹ = 0: nothing in the LMGC90 sums, natural map 0
        vec3<T> u_open = u;
        u_open[0] += c.bias;
        sum_u += double(u_open.squaredNorm());
        continue;
      }
      const vec3<T> r0 = c.impulse;
      const vec3<T> r1 = local_solution(c, u, settings);
      sums.add(r0, r1, vec3<T>(c.delassus * r0), vec3<T>(c.delassus * r1));
      vec3<T> u_full = u;
      u_full[0] += c.bias;
      vec3<T> shifted = r0 - u_full;
      shifted[0] -= c.friction * std::sqrt(u_full[1] * u_full[1] + u_full[2] * u_full[2]);
      sum_f += double((r0 - math::project_onto_cone(shifted, c.friction)).squaredNorm());
      sum_r += double(r0.squaredNorm());
      sum_u += double(u_full.squaredNorm());
    }
    return finish_measures(sums, sum_f, sum_q, sum_r, sum_u, problem.size());
  }

 private:
  /// A general record at p = 0 whose local velocity u (bias not included) does not close it.
  template <std::floating_point T>
  MOREAU_FORCE_INLINE static bool is_unloaded_opening(const contact::rigid_contact_record<T>& c,
                                                      const vec3<T>& u) noexcept {
    return c.impulse[0] == T(0) && c.impulse[1] == T(0) && c.impulse[2] == T(0) && u[0] + c.bias >= T(0);
  }

  template <bool Relaxed, class Record, class T>
  MOREAU_FORCE_INLINE static void sweep_once(const contact::contact_problem<Record>& problem, T omega) {
    for (Record& c : problem.contacts) update_contact<Relaxed, false>(problem, c, omega);
  }

  /// One contact's local solve and update. InColour: the update leaves the static slot alone
  /// (contact_problem::apply_impulse<true>), so contacts of one colour run on any thread.
  template <bool Relaxed, bool InColour, class Record, class T>
  MOREAU_FORCE_INLINE static void update_contact(const contact::contact_problem<Record>& problem, Record& c, T omega) {
    using impulse = typename Record::impulse_type;
    // An unloaded contact that is not closing stays unloaded: at p_old = 0 the one-contact
    // solution is r = 0 iff b_n = u_n + bias ≥ 0, so Δp = 0 and the tangential velocity, the
    // relaxation and the update can be skipped. The result is the full solve's, bit for bit
    // up to the sign of zero; open contacts within the alert distance are a third of a
    // settling bed's.
    if (is_zero(c.impulse) && problem.normal_velocity(c) + c.bias >= T(0)) return;
    impulse p = local_solution(c, problem.local_velocity(c));
    if constexpr (Relaxed) {
      if constexpr (Record::has_tangent)
        p = relaxed(p, c.impulse, omega, c.tangent.friction);
      else
        p = relaxed(p, c.impulse, omega, T(0));
    }
    const impulse dp = p - c.impulse;
    c.impulse = p;
    problem.template apply_impulse<InColour>(c, dp);
  }

  /// The coloured order (order::coloured): the same blocks of sweeps and checks as solve(), the
  /// contacts of a colour shared among the threads, the last group by one thread, and each check
  /// summed over fixed chunks added in order (core/parallel.hpp): the same numbers for any
  /// number of threads. Without OpenMP it runs the same code on one thread.
  template <class Record>
  solve_report solve_coloured(const contact::contact_problem<Record>& problem, const parameters& params) const {
    solve_report report;
    const std::size_t n = problem.size();
    if (n == 0) return report;
    using T = typename contact::contact_problem<Record>::scalar;
    const T omega = T(params.relaxation);
    const std::uint32_t whole[2] = {0, static_cast<std::uint32_t>(n)};
    const std::span<const std::uint32_t> groups =
        problem.group_start.empty() ? std::span<const std::uint32_t>(whole) : problem.group_start;
    require(groups.size() >= 2 && groups.back() == n, "moreau::solvers::nonlinear_gauss_seidel",
            "a coloured problem's group starts must end at its size", groups.back());
    std::vector<measure_sums>& partial = chunk_sums_;
    partial.assign(chunk_count(n), {});
    bool converged = false;
    std::chrono::steady_clock::time_point t_check;
    MOREAU_OMP(parallel if (n > parallel_minimum))
    {
      for (int block = 0; block < params.max_checks; ++block) {
        const int sweeps = block == 0 && params.check_after_first_sweep ? 1 : params.sweeps_per_check;
        for (int sweep = 0; sweep < sweeps; ++sweep) {
          if (omega == T(1))
            sweep_coloured<false>(problem, groups, omega);
          else
            sweep_coloured<true>(problem, groups, omega);
        }
        MOREAU_OMP(single)
        t_check = std::chrono::steady_clock::now();
        MOREAU_OMP(for schedule(static))
        for (std::size_t chunk = 0; chunk < partial.size(); ++chunk) {
          measure_sums s;
          const auto [first, last] = chunk_of(chunk, n);
          for (std::size_t k = first; k < last; ++k) add_measures(problem, k, no_visit{}, s);
          partial[chunk] = s;
        }
        MOREAU_OMP(single)
        {
          measure_sums total;
          for (const measure_sums& s : partial) total.merge(s);
          report.iterations += sweeps;
          report.threads = std::max(report.threads, team_size());
          report.measures = finish_measures(problem, total);
          report.check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_check).count();
          ++report.checks;
          report.error = Criterion::error(report.measures);
          converged = report.converged = Criterion::converged(report.measures, params.tolerance);
        }
        if (converged) break;
      }
    }
    return report;
  }

  // Inside the parallel region of solve_coloured: every thread calls it.
  template <bool Relaxed, class Record, class T>
  static void sweep_coloured(const contact::contact_problem<Record>& problem, std::span<const std::uint32_t> groups,
                             T omega) {
    Record* const c = problem.contacts.data();
    for (std::size_t g = 0; g + 1 < groups.size(); ++g) {
      const std::size_t first = groups[g], last = groups[g + 1];
      if (first == last) continue;
      if (g + 2 == groups.size()) {
        MOREAU_OMP(single)
        for (std::size_t k = first; k < last; ++k) update_contact<Relaxed, false>(problem, c[k], omega);
      } else {
        MOREAU_OMP(for schedule(static))
        for (std::size_t k = first; k < last; ++k) update_contact<Relaxed, true>(problem, c[k], omega);
      }
    }
  }

  /// ω p_new + (1−ω) p_old, back in the cone K_μ when ω > 1 (projected SOR). Between two
  /// impulses of the cone (ω ≤ 1) the blend stays in it; past p_new it can leave: a contact that
  /// takes off (p_new = 0) would get −(ω−1) p_old, an attraction, and keep a tail of impulses
  /// shrinking by (1−ω) per sweep (measured: denormal values that doubled the sweep cost).
  template <class V, class T> static V relaxed(const V& p_new, const V& p_old, T omega, T mu) noexcept {
    const V p = omega * p_new + (T(1) - omega) * p_old;
    if (omega <= T(1)) return p;
    if constexpr (std::is_arithmetic_v<V>) {
      return std::max(V(0), p);
    } else {
      if (p[0] >= T(0) && p[1] * p[1] + p[2] * p[2] <= mu * mu * p[0] * p[0]) return p;  // inside: no sqrt
      return math::project_onto_cone(vec3<T>(p), mu);
    }
  }

  // A coloured solve's per-chunk check sums, kept from solve to solve (no allocation a step).
  struct no_chunk_sums {};
  MOREAU_NO_UNIQUE_ADDRESS mutable std::conditional_t<solvers::order::is_coloured_v<Order>, std::vector<measure_sums>,
                                                      no_chunk_sums>
      chunk_sums_;

  template <class V> static bool is_zero(const V& p) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return p == V(0); else return p[0] == 0 && p[1] == 0 && p[2] == 0;
  }

  template <class V> static V scale(const V& w, const V& r) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return w * r; else return w.cwiseProduct(r);
  }
  template <class V> static auto square(const V& v) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return v * v; else return v.squaredNorm();
  }
  template <class V> static auto& normal_of(V& v) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return v; else return v[0];
  }
  template <class V> static auto normal_of(const V& v) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return v; else return v[0];
  }
};

}  // namespace moreau::solvers
