// SPDX-License-Identifier: MIT
// The reference jet of MODEL.md §7 with angular garnet: every abrasive bead is a random
// garnet-like convex polyhedron of the bead's volume-equivalent diameter, the water beads stay
// spheres (run_jet<polyhedral_jet_config>; the paper's stated next step). It prints the result line of
// awj_jet (same keys, after shape=…) so the two compare one to one; `--compare` runs the sphere
// jet on the same parameters and seed too. Defaults: h = 10 mm, Cv = 5 % (the paper's densest
// point), 20-vertex grains with axes 1 : 0.8 : 0.6.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

#include <moreau/jet.hpp>

namespace {

void print_result_line(const char* shape, const moreau::jet::jet_run& run, const moreau::jet::jet_result& r,
                       double wall_s) {
  std::printf("shape=%s h_mm=%.2f cv_percent=%.2f force_n=%.3f rg_mm=%.4f pmax_mpa=%.2f correlation_percent=%.2f "
              "force_eq5_n=%.3f force_mass_conservation_n=%.3f momentum_balance=%.3f seeds=1 wall_s=%.1f\n",
              shape, run.parameters.standoff * 1e3, run.parameters.abrasive_volume_ratio * 100, r.profile.mean_force,
              r.fit.gaussian_radius * 1e3, r.fit.peak_pressure * 1e-6, r.fit.correlation_percent, r.force_eq5,
              r.force_mass_conservation, r.momentum_balance, wall_s);
  std::fflush(stdout);
}

void print_details(const moreau::jet::jet_run& run) {
  const auto& s = run.sample;
  std::printf("  sample: %zu beads (%zu dropped), %zu abrasive, Cv achieved %.3f %%, settled %s in %d steps, "
              "H_s = %.3f mm, phi = %.3f\n",
              s.beads, s.dropped, s.phases.abrasive_count, 100 * s.phases.achieved_volume_ratio,
              s.settled ? "yes" : "no (step cap)", s.settle_steps, s.height * 1e3, s.packing_fraction);
  std::printf("  flight: dt %.3g s, %llu steps, max interpenetration %.3g (of the inscribed radius), "
              "%llu unconverged steps; cost: deposit %.2f s, settling %.2f s, flight %.2f s\n",
              run.time_step, static_cast<unsigned long long>(run.flight.steps), run.flight.max_interpenetration,
              static_cast<unsigned long long>(run.flight.unconverged_steps), run.deposit_seconds, run.settle_seconds,
              run.flight_seconds);
  moreau::print_table(std::cout, run.flight);
}

[[noreturn]] void usage(int code) {
  std::printf("polyhedral_abrasive: the MODEL.md s. 7 jet with garnet grains as convex polyhedra\n"
              "  --h MM         stand-off (default 10)\n"
              "  --cv PERCENT   abrasive volume ratio (default 5)\n"
              "  --seed N       seed of every random choice (default 1)\n"
              "  --vertices N   points per grain hull (default 20)\n"
              "  --compare      also run the sphere jet (awj_jet) on the same parameters\n"
              "  --help         this list\n");
  std::exit(code);
}

}  // namespace

int main(int argc, char** argv) {
  moreau::jet::jet_parameters p;
  p.standoff = 10e-3;
  p.abrasive_volume_ratio = 0.05;
  bool compare = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    const auto value = [&]() -> double {
      if (i + 1 >= argc) usage(2);
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !std::isfinite(v)) {
        std::fprintf(stderr, "polyhedral_abrasive: %s needs a number, got '%s'\n", argv[i - 1], argv[i]);
        std::exit(2);
      }
      return v;
    };
    if (a == "--h") p.standoff = value() * 1e-3;
    else if (a == "--cv") p.abrasive_volume_ratio = value() / 100;
    else if (a == "--seed") p.seed = static_cast<std::uint64_t>(value());
    else if (a == "--vertices") p.grains.vertex_count = static_cast<int>(value());
    else if (a == "--compare") compare = true;
    else if (a == "--help") usage(0);
    else {
      std::fprintf(stderr, "polyhedral_abrasive: unknown option '%s' (see --help)\n", argv[i]);
      return 2;
    }
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const auto run = moreau::jet::run_jet<moreau::jet::polyhedral_jet_config>(p);
    const auto result = moreau::jet::analyze(run);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    print_result_line("polyhedra", run, result, wall);
    print_details(run);
    if (compare) {
      const auto t1 = std::chrono::steady_clock::now();
      const auto spheres = moreau::jet::run_jet(p);
      const auto sphere_result = moreau::jet::analyze(spheres);
      print_result_line("spheres", spheres, sphere_result,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
      print_details(spheres);
    }
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "polyhedral_abrasive: %s\n", e.what());
    return 1;
  }
  return 0;
}
