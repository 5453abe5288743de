// SPDX-License-Identifier: MIT
// Hard frictional-contact problems of our own (issue #28), written in the FCLIB local form from
// a step of a world (world::local_problem()): the scenes where NLGS stalls, small enough to
// commit. benchmarks/fclib_problems/ holds their output; fclib_work_precision and fclib_solve
// read them like ../shared/fclib.
//   kapla_tower       6 levels of 2 planks 15 x 3 x 1 mm (density 500), alternate levels turned
//                     90 degrees, on a floor: face manifolds, strong coupling, mu = 0.5
//   rock_pile         48 garnet-like grains (20 vertices, d = 2 mm) dropped into a box, 400 steps
//   mass_ratio_stack  12 spheres on a floor, densities 10 and 10 000 alternating (mass ratio 1e3)
//   tight_column      30 spheres of r = 1 mm in a square box 2.2 mm wide (stacked zig-zag)
// Needs HDF5 (configure the bench preset with -D MOREAU_ENABLE_HDF5=ON).
//   make_hard_problems [out_dir=.]
#include <cstdio>
#include <filesystem>
#include <string>

#include <moreau/moreau.hpp>
#ifdef MOREAU_HAS_HDF5
#include <moreau/io/fclib.hpp>
#endif

namespace {
using namespace moreau;
// NLGS alone, as when the committed files were written (named: not solvers::automatic).
struct spheres_nlgs : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<>;
};
struct polyhedra_only : spheres_nlgs {
  using shapes = shape_set<moreau::shapes::convex_polyhedron<double>>;
};

template <class World>
void write(const World& w, const std::filesystem::path& file, const std::string& title, const std::string& what) {
#ifdef MOREAU_HAS_HDF5
  const auto problem = w.local_problem();
  io::write_fclib_local(file, problem, io::fclib_info{title, what + " (moreau, benchmarks/fclib_hard)", ""});
  std::printf("%s: %lld contacts, step %llu, last step %d sweeps (converged %d), wrote %s\n", title.c_str(),
              static_cast<long long>(problem.friction.size()), static_cast<unsigned long long>(w.step_count()),
              w.last_report().solver.iterations, int(w.last_report().solver.converged), file.string().c_str());
#else
  (void)w, (void)file, (void)title, (void)what;
#endif
}

template <class World> void box_walls(World& w, double half, std::uint32_t m) {
  w.add(boundaries::plane<double>{}, m);
  w.add(boundaries::plane<double>{.point = {-half, 0, 0}, .normal = {1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {half, 0, 0}, .normal = {-1, 0, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, -half, 0}, .normal = {0, 1, 0}}, m);
  w.add(boundaries::plane<double>{.point = {0, half, 0}, .normal = {0, -1, 0}}, m);
}

const solvers::nonlinear_gauss_seidel<>::parameters hard_solver{.tolerance = 1e-4, .sweeps_per_check = 10,
                                                                 .max_checks = 1000};
}  // namespace

int main(int argc, char** argv) {
#ifndef MOREAU_HAS_HDF5
  (void)argc, (void)argv;
  std::fprintf(stderr, "make_hard_problems: built without HDF5 (cmake --preset bench -D MOREAU_ENABLE_HDF5=ON)\n");
  return 2;
#else
  const std::filesystem::path out = argc > 1 ? argv[1] : ".";
  std::filesystem::create_directories(out);
  {  // Kapla tower
    world<polyhedra_only> w{{.contact_law = {.friction = 0.5}, .solver = hard_solver}};
    const auto wood = w.add_material({.density = 500});
    w.add(boundaries::plane<double>{}, wood);
    const double length = 15e-3, width = 3e-3, thickness = 1e-3;
    const auto plank = shapes::box<double>(length, width, thickness);
    const quat<double> turned(Eigen::AngleAxisd(M_PI / 2, vec3<double>::UnitZ()));
    for (int level = 0; level < 6; ++level)
      for (int k = 0; k < 2; ++k) {
        const double offset = (k - 0.5) * (length / 2);
        const bool even = level % 2 == 0;
        const vec3<double> x = even ? vec3<double>{0, offset, thickness * (level + 0.5)}
                                    : vec3<double>{offset, 0, thickness * (level + 0.5)};
        w.add_body(plank, {.position = x, .orientation = even ? quat<double>::Identity() : turned, .material = wood});
      }
    for (int k = 0; k < 20; ++k) w.step(1e-4);
    write(w, out / "Moreau_KaplaTower-6x2.hdf5", "Moreau_KaplaTower", "a Kapla-like tower of 12 planks, 6 levels of 2");
  }
  {  // rock pile
    world<polyhedra_only> w{{.contact_law = {.friction = 0.6}, .solver = hard_solver}};
    const auto rock = w.add_material({.density = 4100});
    box_walls(w, 6e-3, rock);
    split_mix64 rng(5);
    for (int k = 0; k < 48; ++k) {
      const int i = k % 4, j = (k / 4) % 4, l = k / 16;
      w.add_body(shapes::random_grain<double>({.equivalent_diameter = 2e-3}, rng()),
                 {.position = {2.8e-3 * (i - 1.5), 2.8e-3 * (j - 1.5), 1.6e-3 + 2.8e-3 * l}, .material = rock});
    }
    for (int k = 0; k < 400; ++k) w.step(1e-4);
    write(w, out / "Moreau_RockPile-48.hdf5", "Moreau_RockPile", "48 garnet-like polyhedral rocks settling in a box");
  }
  {  // mass ratio 1e3
    world<spheres_nlgs> w{{.contact_law = {.friction = 0.3}, .solver = hard_solver}};
    const auto light = w.add_material({.density = 10}), heavy = w.add_material({.density = 10000});
    w.add(boundaries::plane<double>{}, light);
    for (int k = 0; k < 12; ++k)
      w.add_body(shapes::sphere<double>{1e-3}, {.position = {1e-5 * (k % 3), 0, 1e-3 + 2e-3 * k},
                                               .material = k % 2 == 0 ? light : heavy});
    for (int k = 0; k < 5; ++k) w.step(1e-4);
    write(w, out / "Moreau_MassRatioStack-12.hdf5", "Moreau_MassRatioStack",
          "a column of 12 spheres with densities 10 and 10 000 alternating (mass ratio 1e3)");
  }
  {  // spheres in a tight box
    world<spheres_nlgs> w{{.contact_law = {.friction = 0.4}, .solver = hard_solver}};
    const auto glass = w.add_material({.density = 2500});
    box_walls(w, 1.1e-3, glass);
    for (int k = 0; k < 30; ++k)
      w.add_body(shapes::sphere<double>{1e-3},
                 {.position = {(k % 2 == 0 ? -1 : 1) * 0.05e-3, (k % 4 < 2 ? -1 : 1) * 0.05e-3, 1e-3 + 1.95e-3 * k},
                  .material = glass});
    for (int k = 0; k < 100; ++k) w.step(1e-4);
    write(w, out / "Moreau_TightColumn-30.hdf5", "Moreau_TightColumn",
          "30 spheres of r = 1 mm stacked in a square box 2.2 mm wide");
  }
  return 0;
#endif
}
