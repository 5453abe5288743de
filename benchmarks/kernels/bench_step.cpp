// SPDX-License-Identifier: MIT
// Full-step cost on the dense packings of bench_nlgs: ns per body per step and the share of
// detection and solve, with the solver at QM/16 1e-4, a check every 10 sweeps, warm start.
// One line per N:  bodies=… ns_per_body_step=… detection_share=… solve_share=…
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../common/dense_packing.hpp"

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{1000, 10000, 100000};
  if (argc > 1) sizes = {std::size_t(std::atoll(argv[1]))};
  const double r = 1e-3, dt = 1e-4;
  const int steps = 20;
  for (const std::size_t n : sizes) {
    moreau::world<moreau::defaults<double>> w{{.contact_law = {.friction = 0.3},
                                               .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 100}}};
    moreau::bench::fill_deposit(w, n, r);
    for (int k = 0; k < 30; ++k) w.step(dt);
    moreau::run_totals t;
    for (int k = 0; k < steps; ++k) t.add(w.step(dt));
    const double total = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
    std::printf("bodies=%zu contacts=%zu ns_per_body_step=%.0f detection_share=%.3f solve_share=%.3f "
                "sweeps_per_step=%.1f\n",
                w.body_count(), w.last_report().contacts, total * 1e9 / (double(steps) * double(w.body_count())),
                t.detection_seconds / total, t.solve_seconds / total, double(t.iterations) / steps);
    std::fflush(stdout);
  }
}
