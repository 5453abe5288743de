// SPDX-License-Identifier: MIT
// NLGS kernel cost on dense settled packings of N spheres (common/dense_packing.hpp;
// Coulomb μ = 0.3, rotation):
// ns per contact per sweep (checks excluded) and sweeps to reach QM/16 1e-4 from the warm
// start. One line per bed and N:  bed=… bodies=… contacts=… ns_per_contact_sweep=… sweeps_to_1e-4=…
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "../common/dense_packing.hpp"

int main(int argc, char** argv) {
  using moreau::bench::bed_shape;
  // Arguments: [N] [tall|layer]; by default the tall bed at N = 1e3, 1e4, 3e4 (1e5 contacts),
  // 1e5, then the layer at the same N.
  std::vector<std::size_t> sizes{1000, 10000, 30000, 100000};
  if (argc > 1) sizes = {std::size_t(std::atoll(argv[1]))};
  std::vector<bed_shape> beds{bed_shape::as_tall_as_wide, bed_shape::layer};
  if (argc > 2) beds = {std::string_view(argv[2]) == "layer" ? bed_shape::layer : bed_shape::as_tall_as_wide};
  const double r = 1e-3, dt = 1e-4;
  for (const bed_shape bed : beds) {
    for (const std::size_t n : sizes) {
      moreau::world<moreau::defaults<double>> w{
          {.contact_law = {.friction = 0.3}, .solver = {.tolerance = 1e-4, .sweeps_per_check = 10, .max_checks = 100}}};
      moreau::bench::fill_deposit(w, n, r, bed);
      for (int k = 0; k < 30; ++k) w.step(dt);  // warm the contact network up under gravity
      // Sweeps to QM/16 1e-4 from the warm start, checked after every sweep.
      w.parameters().solver = {.tolerance = 1e-4, .sweeps_per_check = 1, .max_checks = 10000};
      const int sweeps_to_tol = w.step(dt).solver.iterations;
      const bool converged = w.last_report().solver.converged;
      // Fixed work: 50 sweeps then one check (tolerance unreachable), to time the sweep itself.
      w.parameters().solver = {
          .tolerance = 1e-300, .sweeps_per_check = 50, .max_checks = 1, .check_after_first_sweep = false};
      double best_ns = 1e300;
      std::size_t contacts = 0;
      for (int rep = 0; rep < 3; ++rep) {
        const auto& s = w.step(dt);
        contacts = s.contacts;
        const double ns = (s.solve_seconds - s.solver.check_seconds) * 1e9 / (50.0 * double(s.contacts));
        best_ns = std::min(best_ns, ns);
      }
      std::printf("bed=%s bodies=%zu contacts=%zu ns_per_contact_sweep=%.1f sweeps_to_1e-4=%d converged=%d\n",
                  moreau::bench::bed_name(bed), w.body_count(), contacts, best_ns, sweeps_to_tol, int(converged));
      std::fflush(stdout);
    }
  }
}
