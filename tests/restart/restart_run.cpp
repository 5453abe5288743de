// SPDX-License-Identifier: MIT
// Checkpoint and restart across processes (io/checkpoint.hpp). One scene per Config; each mode
// builds the scene the same way, then
//   restart_run SCENE full N          steps N times, prints the state hash
//   restart_run SCENE first K FILE    steps K times, writes the checkpoint FILE
//   restart_run SCENE second FILE M   reads FILE into the rebuilt scene, steps M times, prints the hash
// run_restart.cmake runs full N, then first K and second N−K in two more processes, and asks
// for the same hash. Bodies are removed and a material changed before K, so the restart drops
// bodies by id and restores masses and the material table.
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <moreau/io/checkpoint.hpp>
#include <moreau/io/state_hash.hpp>
#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
struct frictionless_points : defaults<double> {
  using kinematics = translation_only;
  using contact_law = contact::frictionless;
};
struct mixed_shapes : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
};
struct hertz_verlet : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
};

template <class World> void build(World& w) {
  const auto glass = w.add_material({.density = 2500});
  w.add_material({.density = 4100});
  w.add(boundaries::plane<double>{}, glass);
  w.add(boundaries::cylinder<double>{.origin = {0, 0, -1e-3}, .radius = 6e-3, .length = 0.1}, glass);
  split_mix64 rng(11);
  // Compliant contacts act only on overlaps: those beads are thrown onto the floor, to touch within the run.
  const double spacing = 2.3e-3, speed = World::is_compliant ? 8.0 : 0.1;
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const body_state<double> s{.position = {spacing * (i - 1.5) + 1e-4 * rng.uniform(), spacing * (j - 1.5),
                                                1.2e-3 + spacing * k},
                                   .velocity = {0, 0, -speed * (0.5 + 0.5 * rng.uniform())},
                                   .material = glass};
        if constexpr (World::has_polyhedra) {
          if ((i + j + k) % 3 == 0) {
            w.add_body(moreau::shapes::random_grain<double>({.equivalent_diameter = 1.8e-3}, rng()), s);
            continue;
          }
        }
        w.add_body(moreau::shapes::sphere<double>{0.8e-3 + 0.2e-3 * rng.uniform()}, s);
      }
}

template <class World> double time_step() {
  if constexpr (World::integrator_type::category == integrator_category::explicit_force) return 2e-7;
  return 1e-4;
}

template <class World> void step_from(World& w, std::uint64_t until) {
  while (w.step_count() < until) {
    if (w.step_count() == 40) {  // part of the run before any checkpoint: removal and a material change
      w.remove_bodies_if_not([&](std::size_t slot) { return w.bodies().id[slot] % 7 != 3; });
      w.set_body_material(2, 1);
    }
    w.step(time_step<World>());
  }
}

template <class Config> int run(const std::string& mode, int argc, char** argv) {
  world<Config> w{{.solver = {.tolerance = 1e-6}}};
  if constexpr (std::is_same_v<Config, hertz_verlet>) w.parameters().contact_law.young_modulus = 1e7;
  build(w);
  if (mode == "full" && argc == 4) {
    step_from(w, std::strtoull(argv[3], nullptr, 10));
  } else if (mode == "first" && argc == 5) {
    step_from(w, std::strtoull(argv[3], nullptr, 10));
    io::write_checkpoint(w, argv[4]);
    return 0;
  } else if (mode == "second" && argc == 5) {
    io::read_checkpoint(w, argv[3]);
    step_from(w, w.step_count() + std::strtoull(argv[4], nullptr, 10));
  } else {
    std::fprintf(stderr, "usage: restart_run SCENE full N | first K FILE | second FILE M\n");
    return 2;
  }
  std::printf("state_hash=0x%016" PRIx64 " bodies=%zu steps=%" PRIu64 " contacts=%zu\n", io::state_hash(w),
              w.body_count(), w.step_count(), w.contacts().size());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: restart_run spheres|frictionless|mixed|hertz full N | first K FILE | second FILE M\n");
    return 2;
  }
  const std::string scene = argv[1], mode = argv[2];
  try {
    if (scene == "spheres") return run<defaults<double>>(mode, argc, argv);
    if (scene == "frictionless") return run<frictionless_points>(mode, argc, argv);
    if (scene == "mixed") return run<mixed_shapes>(mode, argc, argv);
    if (scene == "hertz") return run<hertz_verlet>(mode, argc, argv);
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "restart_run: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "restart_run: unknown scene '%s'\n", scene.c_str());
  return 2;
}
