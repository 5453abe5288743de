// SPDX-License-Identifier: MIT
// The step on 1 and 2 threads (OpenMP, solvers::order::coloured, contact::verlet_list), the same
// bed in one run: the dense layers of bench_step (common/dense_packing.hpp), settled by 200
// quenched steps, copied, then timed in 5 rounds that each run the same steps on the copy at 1
// thread and on the copy at 2 threads, every step from rest (as bench_step). The copies' state
// hashes at the end say whether the two thread counts gave the same numbers, bit for bit.
//   bench=threads bodies=… contacts=… solve=one_sweep|to_tolerance ns_per_body_step_1=…
//     ns_per_body_step_2=… speedup=… solve_speedup=… identical=yes|no, then the other phases in ns
//     per body-step at 1 and 2 threads (detection_1/_2: predict, broad and narrow phase, colouring;
//     assembly: free velocity and records; update: positions and the contacts' memory)
// solve=one_sweep: one sweep and one check a step (bench_step's O(N) line); to_tolerance: QM/16
// 1e-4, a check every 10 sweeps. Then, per bed, the convergence of the coloured order against
// the shuffled one of the default solver, both sequential, on beds built and settled alike:
//   bench=threads_convergence bodies=… sweeps_per_step_shuffled=… sweeps_per_step_coloured=… ratio=…
// Arguments: [N…] [tall|layer]; by default layers of 1e3 and 1e4 bodies (about 1 min here).
// Built only with MOREAU_ENABLE_OPENMP (a build without OpenMP has one thread).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include <moreau/contact/detection/verlet_list.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/io/state_hash.hpp>

#include "../common/dense_packing.hpp"

namespace {

// The coloured order, and the Verlet list: its pairs are filtered on the threads (the cell
// grid's walk is one thread).
struct coloured_config : moreau::defaults<double> {
  using solver = moreau::solvers::nonlinear_gauss_seidel<moreau::solvers::criteria::qm16, moreau::solvers::order::coloured>;
  using broad_phase = moreau::contact::verlet_list<>;
};
using moreau::bench::bed_shape;
constexpr double dt = 1e-4;
constexpr int rounds = 5;

template <class Config> moreau::world<Config> settled_bed(std::size_t n, bed_shape bed) {
  moreau::world<Config> w(typename moreau::world<Config>::definition{
      .contact_law = {.friction = 0.3}, .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 20}});
  moreau::bench::fill_deposit(w, n, 1e-3, bed);
  moreau::bench::settle_quenched(w, 200, dt, [](const moreau::step_report&) {});
  w.parameters().solver.max_checks = 100;
  return w;
}

struct timing {
  double step = 0, solve = 0, detection = 0, assembly = 0, update = 0;
  std::uint64_t steps = 0, sweeps = 0;
};

template <class World> void time_steps(World& w, int threads, int steps, bool one_sweep, timing& t) {
  moreau::set_threads(threads);
  auto& solver = w.parameters().solver;
  const auto to_tolerance = solver;
  if (one_sweep) {
    solver.sweeps_per_check = 1;
    solver.max_checks = 1;
  }
  moreau::bench::settle_quenched(w, steps, dt, [&](const moreau::step_report& r) {
    t.step += r.detection_seconds + r.free_velocity_seconds + r.solve_seconds + r.update_seconds;
    t.solve += r.solve_seconds;
    t.detection += r.detection_seconds;
    t.assembly += r.free_velocity_seconds;
    t.update += r.update_seconds;
    t.sweeps += r.solver.iterations;
    ++t.steps;
  });
  solver = to_tolerance;
}

void run_bed(std::size_t n, bed_shape bed) {
  const moreau::world<coloured_config> settled = settled_bed<coloured_config>(n, bed);
  const int steps_per_round = int(std::max<std::size_t>(20, 1000000 / settled.body_count()) / rounds);
  for (const bool one_sweep : {true, false}) {
    moreau::world<coloured_config> one = settled, two = settled;
    timing t1, t2;
    for (int round = 0; round < rounds; ++round) {
      time_steps(one, 1, steps_per_round, one_sweep, t1);
      time_steps(two, 2, steps_per_round, one_sweep, t2);
    }
    const double per = 1e9 / (double(t1.steps) * double(one.body_count()));
    const bool identical = moreau::io::state_hash(one) == moreau::io::state_hash(two) && t1.sweeps == t2.sweeps;
    std::printf("bench=threads bed=%s bodies=%zu contacts=%zu solve=%s ns_per_body_step_1=%.0f ns_per_body_step_2=%.0f "
                "speedup=%.3f solve_ns_per_body_step_1=%.0f solve_ns_per_body_step_2=%.0f solve_speedup=%.3f "
                "sweeps_per_step=%.2f identical=%s detection_1=%.0f detection_2=%.0f assembly_1=%.0f assembly_2=%.0f "
                "update_1=%.0f update_2=%.0f\n",
                moreau::bench::bed_name(bed), one.body_count(), one.last_report().contacts,
                one_sweep ? "one_sweep" : "to_tolerance", t1.step * per, t2.step * per, t1.step / t2.step,
                t1.solve * per, t2.solve * per, t1.solve / t2.solve, double(t1.sweeps) / double(t1.steps),
                identical ? "yes" : "no", t1.detection * per, t2.detection * per, t1.assembly * per, t2.assembly * per,
                t1.update * per, t2.update * per);
    std::fflush(stdout);
  }
  // Convergence per sweep, sequential: the default (shuffled) order against the coloured one.
  moreau::world<moreau::defaults<double>> shuffled = settled_bed<moreau::defaults<double>>(n, bed);
  moreau::world<coloured_config> coloured = settled;
  timing ts, tc;
  time_steps(shuffled, 1, 100, false, ts);
  time_steps(coloured, 1, 100, false, tc);
  const double s = double(ts.sweeps) / double(ts.steps), c = double(tc.sweeps) / double(tc.steps);
  std::printf("bench=threads_convergence bed=%s bodies=%zu sweeps_per_step_shuffled=%.2f sweeps_per_step_coloured=%.2f "
              "ratio=%.3f\n",
              moreau::bench::bed_name(bed), n, s, c, c / s);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  bed_shape bed = bed_shape::layer;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    if (a == "tall")
      bed = bed_shape::as_tall_as_wide;
    else if (a == "layer")
      bed = bed_shape::layer;
    else
      sizes.push_back(std::size_t(std::atoll(argv[k])));
  }
  if (sizes.empty()) sizes = {1000, 10000};
  std::printf("# bench_threads: OpenMP %s, %d threads available\n", moreau::has_openmp ? "on" : "off",
              moreau::available_threads());
  for (const std::size_t n : sizes) run_bed(n, bed);
}
