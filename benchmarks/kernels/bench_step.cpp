// SPDX-License-Identifier: MIT
// Full-step cost on the dense packings of bench_nlgs at rest: brought to rest by 200 quenched
// steps (common/dense_packing.hpp), then timed over max(20, 2e6/N) more steps that each start
// from rest (the quench between them is not timed; 2e6 body-steps keep the small beds above
// the timer's noise). Reports ns per body per step and the share of
// detection and solve, with the solver at QM/16 1e-4, a check every 10 sweeps, warm start;
// ns_per_body_sweep is the solve time without its checks, per sweep and body.
// Started from rest rather than left free, because a freed geometric deposit creeps for
// thousands of steps, and the sweeps it needs then measure the creep, not the engine.
// Both beds of common/dense_packing.hpp: the tall one (depth ∝ N^(1/3), so the sweeps per step
// grow with N) and the layer of fixed depth (the O(N) test: same sweeps, cost per body flat).
// Every bed is built and settled first; the timed steps of each solve setting then run in
// `rounds` rounds, each round timing every bed in turn, so that beds of different N meet the
// same state of the machine (on a shared VM a slow spell lasts minutes: one 1e3 layer
// measured 595–604 ns per body-step before a 1e5 run and 812 right after it).
// Two lines per bed and N:  bed=… bodies=… solve=… ns_per_body_step=… detection_share=… solve_share=…
// solve=to_tolerance: QM/16 1e-4, a check every 10 sweeps; solve=one_sweep: the same steps with
// one sweep and one check each, so the same work per step whatever N (the O(N) test), and how
// often QM/16 held after that sweep (held_after_one_sweep) with its two parts, Quad and
// Maxm/16.666, over the tolerance; quad_held_after_one_sweep is how often LMGC90's lax norm
// 'Quad' alone held (where it is 1, a solve to Quad at that tolerance is the one-sweep line).
// unconverged_settle_steps counts the last 50 settling steps that hit their sweep cap;
// round_min/round_max: the cheapest and dearest round's ns per body-step.
// Then, per bed and solve with more than one N, the ratio largest N / smallest N of the cost
// per body-step:  bed=… solve=… ratio_bodies=… ratio=… ratio_round_min=… ratio_round_max=…
// (ratio: of the means over all timed steps; the round figures: of the two beds' costs in the
// same round).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>
#include <vector>

#include "../common/dense_packing.hpp"

namespace {

using world_type = moreau::world<moreau::defaults<double>>;
using moreau::bench::bed_shape;

constexpr int rounds = 5;
constexpr double dt = 1e-4;

// One timed solve setting on one bed, summed over the rounds.
struct solve_totals {
  moreau::run_totals t;
  double quad_sum = 0, maxm_sum = 0;
  int held = 0, quad_held = 0;
  std::vector<double> round_ns;  // ns per body-step of each round

  [[nodiscard]] double seconds() const {
    return t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
  }
  [[nodiscard]] double ns_per_body_step(std::size_t bodies) const {
    return seconds() * 1e9 / (double(t.steps) * double(bodies));
  }
};

struct timed_bed {
  bed_shape bed;
  std::unique_ptr<world_type> w;
  int steps_per_round = 0;
  int unconverged_settle = 0;
  solve_totals solve[2];  // to tolerance, one sweep
};

timed_bed build(bed_shape bed, std::size_t n) {
  const double r = 1e-3;
  const int settle_steps = 200;
  timed_bed b;
  b.bed = bed;
  b.w = std::make_unique<world_type>(world_type::definition{
      .contact_law = {.friction = 0.3}, .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 100}});
  world_type& w = *b.w;
  moreau::bench::fill_deposit(w, n, r, bed);
  // Relaxing needs no converged solve: at most 200 sweeps a step while settling.
  w.parameters().solver.max_checks = 20;
  int settled = 0;
  moreau::bench::settle_quenched(w, settle_steps, dt, [&](const moreau::step_report& s) {
    if (++settled > settle_steps - 50 && !s.solver.converged) ++b.unconverged_settle;
  });
  w.parameters().solver.max_checks = 100;
  b.steps_per_round = int(std::max<std::size_t>(20, 2000000 / w.body_count()) / rounds);
  return b;
}

// One round's steps of one solve setting: solved to the tolerance (a check every 10 sweeps),
// or with one sweep and one check a step, the work of a step at rest whatever N.
void time_round(timed_bed& b, bool one_sweep) {
  world_type& w = *b.w;
  auto& solver = w.parameters().solver;
  const auto to_tolerance = solver;
  if (one_sweep) {
    solver.sweeps_per_check = 1;
    solver.max_checks = 1;
  }
  solve_totals& s = b.solve[one_sweep ? 1 : 0];
  const double before = s.seconds();
  moreau::bench::settle_quenched(w, b.steps_per_round, dt, [&](const moreau::step_report& rep) {
    s.t.add(rep);
    const auto& m = rep.solver.measures;
    namespace criteria = moreau::solvers::criteria;
    s.quad_sum += criteria::quad::error(m) / to_tolerance.tolerance;
    s.maxm_sum += std::max(m.maxm_dv, m.maxm_dvr) / criteria::qm16::max_factor / to_tolerance.tolerance;
    s.held += criteria::qm16::converged(m, to_tolerance.tolerance) ? 1 : 0;
    s.quad_held += criteria::quad::converged(m, to_tolerance.tolerance) ? 1 : 0;
  });
  solver = to_tolerance;
  s.round_ns.push_back((s.seconds() - before) * 1e9 / (double(b.steps_per_round) * double(w.body_count())));
}

void print(const timed_bed& b, bool one_sweep) {
  const world_type& w = *b.w;
  const solve_totals& s = b.solve[one_sweep ? 1 : 0];
  const double steps = double(s.t.steps);
  const double total = s.seconds();
  const double body_steps = steps * double(w.body_count());  // for the per-phase figures
  const auto [lo, hi] = std::minmax_element(s.round_ns.begin(), s.round_ns.end());
  std::printf("bed=%s bodies=%zu contacts=%zu solve=%s ns_per_body_step=%.0f detection_ns_per_body=%.0f "
              "detection_share=%.3f solve_share=%.3f sweeps_per_step=%.1f ns_per_body_sweep=%.1f steps=%.0f "
              "unconverged_settle_steps=%d round_min=%.0f round_max=%.0f",
              moreau::bench::bed_name(b.bed), w.body_count(), w.last_report().contacts,
              one_sweep ? "one_sweep" : "to_tolerance", s.ns_per_body_step(w.body_count()),
              s.t.detection_seconds * 1e9 / body_steps, s.t.detection_seconds / total, s.t.solve_seconds / total,
              double(s.t.iterations) / steps,
              (s.t.solve_seconds - s.t.check_seconds) * 1e9 / (double(s.t.iterations) * double(w.body_count())),
              steps, b.unconverged_settle, *lo, *hi);
  if (one_sweep)
    std::printf(" held_after_one_sweep=%.3f quad_held_after_one_sweep=%.3f mean_quad_over_tol=%.3f "
                "mean_maxm16_over_tol=%.3f",
                s.held / steps, s.quad_held / steps, s.quad_sum / steps, s.maxm_sum / steps);
  std::printf("\n");
}

// Cost per body-step of the largest bed over the smallest, overall and round by round.
void print_ratio(const timed_bed& small, const timed_bed& large, bool one_sweep) {
  const solve_totals& s = small.solve[one_sweep ? 1 : 0];
  const solve_totals& l = large.solve[one_sweep ? 1 : 0];
  double lo = 1e300, hi = 0;
  for (std::size_t k = 0; k < s.round_ns.size(); ++k) {
    lo = std::min(lo, l.round_ns[k] / s.round_ns[k]);
    hi = std::max(hi, l.round_ns[k] / s.round_ns[k]);
  }
  const std::size_t n_small = small.w->body_count(), n_large = large.w->body_count();
  std::printf("bed=%s solve=%s ratio_bodies=%zu/%zu ratio=%.3f ratio_round_min=%.3f ratio_round_max=%.3f\n",
              moreau::bench::bed_name(small.bed), one_sweep ? "one_sweep" : "to_tolerance", n_large, n_small,
              l.ns_per_body_step(n_large) / s.ns_per_body_step(n_small), lo, hi);
}

}  // namespace

int main(int argc, char** argv) {
  // Arguments: [N|all] [tall|layer]; by default both beds at N = 1e3, 1e4, 1e5 ("all").
  std::vector<std::size_t> sizes{1000, 10000, 100000};
  if (argc > 1 && std::string_view(argv[1]) != "all") sizes = {std::size_t(std::atoll(argv[1]))};
  std::vector<bed_shape> beds{bed_shape::layer, bed_shape::as_tall_as_wide};
  if (argc > 2) beds = {std::string_view(argv[2]) == "layer" ? bed_shape::layer : bed_shape::as_tall_as_wide};
  std::vector<timed_bed> timed;
  for (const bed_shape bed : beds)
    for (const std::size_t n : sizes) timed.push_back(build(bed, n));
  // All rounds solved to the tolerance, then all at one sweep: a one-sweep step leaves the bed
  // less relaxed, and the next step solved to the tolerance would pay for it (7.5 sweeps a step
  // instead of 3.6 at 1e4 when the two alternated).
  for (const bool one_sweep : {false, true})
    for (int round = 0; round < rounds; ++round)
      for (timed_bed& b : timed) time_round(b, one_sweep);
  for (const timed_bed& b : timed)
    for (const bool one_sweep : {false, true}) print(b, one_sweep);
  if (sizes.size() > 1)
    for (std::size_t k = 0; k < timed.size(); k += sizes.size())
      for (const bool one_sweep : {false, true}) print_ratio(timed[k], timed[k + sizes.size() - 1], one_sweep);
  std::fflush(stdout);
}
