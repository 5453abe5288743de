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
// Two lines per bed and N:  bed=… bodies=… solve=… ns_per_body_step=… detection_share=… solve_share=…
// solve=to_tolerance: QM/16 1e-4, a check every 10 sweeps; solve=one_sweep: the same steps with
// one sweep and one check each, so the same work per step whatever N (the O(N) test), and how
// often QM/16 held after that sweep (held_after_one_sweep) with its two parts, Quad and
// Maxm/16.666, over the tolerance; quad_held_after_one_sweep is how often LMGC90's lax norm
// 'Quad' alone held (where it is 1, a solve to Quad at that tolerance is the one-sweep line).
// unconverged_settle_steps counts the last 50 settling steps that hit their sweep cap.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "../common/dense_packing.hpp"

int main(int argc, char** argv) {
  using moreau::bench::bed_shape;
  // Arguments: [N] [tall|layer]; by default both beds at N = 1e3, 1e4, 1e5.
  std::vector<std::size_t> sizes{1000, 10000, 100000};
  if (argc > 1) sizes = {std::size_t(std::atoll(argv[1]))};
  std::vector<bed_shape> beds{bed_shape::layer, bed_shape::as_tall_as_wide};
  if (argc > 2) beds = {std::string_view(argv[2]) == "layer" ? bed_shape::layer : bed_shape::as_tall_as_wide};
  const double r = 1e-3, dt = 1e-4;
  const int settle_steps = 200;
  for (const bed_shape bed : beds) {
    for (const std::size_t n : sizes) {
      moreau::world<moreau::defaults<double>> w{
          {.contact_law = {.friction = 0.3}, .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 100}}};
      moreau::bench::fill_deposit(w, n, r, bed);
      // Relaxing needs no converged solve: at most 200 sweeps a step while settling.
      w.parameters().solver.max_checks = 20;
      int unconverged_settle = 0, settled = 0;
      moreau::bench::settle_quenched(w, settle_steps, dt, [&](const moreau::step_report& s) {
        if (++settled > settle_steps - 50 && !s.solver.converged) ++unconverged_settle;
      });
      w.parameters().solver.max_checks = 100;
      const int steps = int(std::max<std::size_t>(20, 2000000 / n));
      // Two timed runs on the same bed: solved to the tolerance (a check every 10 sweeps), then
      // with one sweep and one check a step, the work of a step at rest whatever N.
      for (const bool one_sweep : {false, true}) {
        auto& solver = w.parameters().solver;
        const auto to_tolerance = solver;
        if (one_sweep) {
          solver.sweeps_per_check = 1;
          solver.max_checks = 1;
        }
        moreau::run_totals t;
        double quad_sum = 0, maxm_sum = 0;
        int held = 0, quad_held = 0;
        moreau::bench::settle_quenched(w, steps, dt, [&](const moreau::step_report& s) {
          t.add(s);
          const auto& m = s.solver.measures;
          quad_sum += moreau::solvers::criteria::quad::error(m) / to_tolerance.tolerance;
          maxm_sum += std::max(m.maxm_dv, m.maxm_dvr) / moreau::solvers::criteria::qm16::max_factor /
                      to_tolerance.tolerance;
          held += moreau::solvers::criteria::qm16::converged(m, to_tolerance.tolerance) ? 1 : 0;
          quad_held += moreau::solvers::criteria::quad::converged(m, to_tolerance.tolerance) ? 1 : 0;
        });
        solver = to_tolerance;
        const double total = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
        const double body_steps = double(steps) * double(w.body_count());
        std::printf("bed=%s bodies=%zu contacts=%zu solve=%s ns_per_body_step=%.0f detection_ns_per_body=%.0f "
                    "detection_share=%.3f solve_share=%.3f sweeps_per_step=%.1f ns_per_body_sweep=%.1f steps=%d "
                    "unconverged_settle_steps=%d",
                    moreau::bench::bed_name(bed), w.body_count(), w.last_report().contacts,
                    one_sweep ? "one_sweep" : "to_tolerance", total * 1e9 / body_steps,
                    t.detection_seconds * 1e9 / body_steps, t.detection_seconds / total, t.solve_seconds / total,
                    double(t.iterations) / steps,
                    (t.solve_seconds - t.check_seconds) * 1e9 / (double(t.iterations) * double(w.body_count())), steps,
                    unconverged_settle);
        if (one_sweep)
          std::printf(" held_after_one_sweep=%.3f quad_held_after_one_sweep=%.3f mean_quad_over_tol=%.3f "
                      "mean_maxm16_over_tol=%.3f",
                      held / double(steps), quad_held / double(steps), quad_sum / steps, maxm_sum / steps);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
}
