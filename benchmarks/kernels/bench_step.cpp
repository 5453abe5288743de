// SPDX-License-Identifier: MIT
// Full-step cost on the dense packings of bench_nlgs at rest: brought to rest by 200 quenched
// steps (common/dense_packing.hpp), then timed over 20 more steps that each start from rest
// (the quench between them is not timed). Reports ns per body per step and the share of
// detection and solve, with the solver at QM/16 1e-4, a check every 10 sweeps, warm start;
// ns_per_body_sweep is the solve time without its checks, per sweep and body.
// Started from rest rather than left free, because a freed geometric deposit creeps for
// thousands of steps, and the sweeps it needs then measure the creep, not the engine.
// Both beds of common/dense_packing.hpp: the tall one (depth ∝ N^(1/3), so the sweeps per step
// grow with N) and the layer of fixed depth (the O(N) test: same sweeps, cost per body flat).
// One line per bed and N:  bed=… bodies=… ns_per_body_step=… detection_share=… solve_share=…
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
  const int steps = 20, settle_steps = 200;
  for (const bed_shape bed : beds) {
    for (const std::size_t n : sizes) {
      moreau::world<moreau::defaults<double>> w{
          {.contact_law = {.friction = 0.3}, .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 100}}};
      moreau::bench::fill_deposit(w, n, r, bed);
      // Relaxing needs no converged solve: at most 200 sweeps a step while settling.
      w.parameters().solver.max_checks = 20;
      moreau::bench::settle_quenched(w, settle_steps, dt, [](const moreau::step_report&) {});
      w.parameters().solver.max_checks = 100;
      moreau::run_totals t;
      moreau::bench::settle_quenched(w, steps, dt, [&](const moreau::step_report& s) { t.add(s); });
      const double total = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
      std::printf("bed=%s bodies=%zu contacts=%zu ns_per_body_step=%.0f detection_share=%.3f solve_share=%.3f "
                  "sweeps_per_step=%.1f ns_per_body_sweep=%.1f\n",
                  moreau::bench::bed_name(bed), w.body_count(), w.last_report().contacts,
                  total * 1e9 / (double(steps) * double(w.body_count())), t.detection_seconds / total,
                  t.solve_seconds / total, double(t.iterations) / steps,
                  (t.solve_seconds - t.check_seconds) * 1e9 / (double(t.iterations) * double(w.body_count())));
      std::fflush(stdout);
    }
  }
}
