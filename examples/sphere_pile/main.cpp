// SPDX-License-Identifier: MIT
// A pile of polydisperse beads settling in a vertical tube on a floor (the canon of the AWJ
// model with its temporary floor, MODEL.md §2.2), run with the default NSCD configuration:
// Moreau–Jean θ = 0.5, NLGS QM/16, Signorini–Coulomb. Prints what the run cost beside how
// accurate it was, and the floor reaction against the weight.
//   usage: sphere_pile [beads=500] [steps=400] [dt=2e-4]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <moreau/moreau.hpp>

// argv[k] as a number, or `fallback` when absent; a text that is not a whole number throws.
double argument(int argc, char** argv, int k, double fallback, const char* name) {
  if (argc <= k) return fallback;
  char* end = nullptr;
  const double v = std::strtod(argv[k], &end);
  moreau::require(end != argv[k] && *end == '\0' && std::isfinite(v), "sphere_pile",
                  std::string(name) + " must be a number", argv[k]);
  return v;
}

int main(int argc, char** argv) {
  try {
    moreau::require(argc <= 4, "sphere_pile", "usage: sphere_pile [beads=500] [steps=400] [dt=2e-4]; arguments",
                    argc - 1);
    const double beads_arg = argument(argc, argv, 1, 500, "beads"), steps_arg = argument(argc, argv, 2, 400, "steps");
    const double dt = argument(argc, argv, 3, 2e-4, "dt");
    moreau::require(beads_arg >= 1 && beads_arg <= 1e7 && beads_arg == std::floor(beads_arg), "sphere_pile",
                    "beads must be a whole number in [1, 1e7]", beads_arg);
    moreau::require(steps_arg >= 1 && steps_arg <= 1e9 && steps_arg == std::floor(steps_arg), "sphere_pile",
                    "steps must be a whole number in [1, 1e9]", steps_arg);
    const int beads = int(beads_arg), steps = int(steps_arg);
    moreau::world<moreau::defaults<double>> w{
        {.contact_law = {.friction = 0.4}, .solver = {.tolerance = 1.666e-4, .sweeps_per_check = 10, .max_checks = 500}}};
    const auto garnet = w.add_material({.density = 4100});
    const auto steel = w.add_material({.density = 7800});
    w.set_interaction(garnet, steel, {.friction = 0.0, .restitution = 0.0});  // smooth tube: floor carries all
    const auto floor = w.add(moreau::boundaries::plane<double>{}, garnet);
    const double R = 0.0025, r_min = 90e-6, r_max = 150e-6;  // 5 mm tube, beads 180–300 µm
    w.add(moreau::boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 0.1}, steel);
    moreau::split_mix64 rng(1);
    const double spacing = 2 * r_max + 1e-6;
    int placed = 0;
    for (int layer = 0; placed < beads; ++layer)
      for (int i = -40; i <= 40 && placed < beads; ++i)
        for (int j = -40; j <= 40 && placed < beads; ++j) {
          const double shift = (layer % 2) * spacing / 2;
          const moreau::vec3<double> x{i * spacing + shift, j * spacing + shift, r_max + layer * spacing};
          if (std::hypot(x.x(), x.y()) > R - r_max - 1e-6) continue;
          w.add_body({r_min + (r_max - r_min) * rng.uniform()}, {.position = x, .material = garnet});
          ++placed;
        }
    double mass = 0;
    for (double im : w.bodies().inverse_mass) mass += 1 / im;
    const double weight = mass * 9.81;
    const double e0 = w.kinetic_energy() + w.potential_energy();
    const auto totals = moreau::integrate(w, dt, steps * dt);
    double bed = 0;
    for (std::size_t i = 0; i < w.body_count(); ++i)
      bed = std::max(bed, w.bodies().position[i].z() + w.bodies().shape[i].radius);
    const double reaction = w.wall_reaction(floor).z();
    std::printf("sphere_pile: %zu beads (garnet, r %.0f-%.0f um) in a %.1f mm tube, dt = %.3g s, %d steps (t = %.3f s)\n",
                w.body_count(), r_min * 1e6, r_max * 1e6, 2e3 * R, dt, steps, w.time());
    std::printf("  bed height                 %.3f mm\n", bed * 1e3);
    std::printf("  floor reaction / weight    %.6f\n", reaction / weight);
    std::printf("  kinetic energy             %.3e J\n", w.kinetic_energy());
    std::printf("  energy change              %.3e J (dissipated by the inelastic contacts)\n",
                w.kinetic_energy() + w.potential_energy() - e0);
    std::printf("  last step: %zu contacts, %d sweeps, QM/16 error %.3g, natural-map error %.3g\n",
                w.last_report().contacts, w.last_report().solver.iterations, w.last_report().solver.error,
                w.last_report().solver.measures.natural_map_error);
    moreau::print_table(std::cout, totals);
    return 0;
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
