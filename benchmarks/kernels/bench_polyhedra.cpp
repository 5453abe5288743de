// SPDX-License-Identifier: MIT
// Polyhedron–polyhedron narrow phase throughput (SAT over faces and Gauss-map-pruned edge
// pairs + face clipping, polyhedron_contacts.hpp) for random garnet-like grains at about 8, 20
// and 50 vertices, on random poses at touching distance (found by bisection along a random direction) ± 2 % of
// the equivalent diameter d = 1 mm, alert 1 % of d.
// One line per size:  vertices=… pairs_per_second=… contact_fraction=… mean_points=…
//
// Then a pile: N random grains (20 vertices, d = 1 mm, ρ = 4100 kg/m³, μ = 0.4) dropped from
// a loose lattice into a box 20 d wide (planes), settled by Moreau–Jean at Δt = 5e-5 s
// (QM/16 1.666e-4), once with NLGS (the default), once with the automatic solver (NLGS, then
// Newton and ADMM when it stalls) and once with Anderson-accelerated NLGS; the last 100 steps
// are timed. One line per solver:
//   pile solver=… bodies=… contacts=… ns_per_body_step=… ns_per_contact_sweep=… sweeps_per_step=…
//   detection_share=… max_interpenetration=… ke_over_mgd=… handed_over_steps=… unconverged_steps=…
//   settle_s=…
// (sweeps_per_step and ns_per_contact_sweep count NLGS sweeps only; settle_s is the whole run.)
// Arguments: [vertices] for one pair size only; `pile [N] [steps] [dt] [nlgs|automatic|accelerated]`
// for the pile only (1000, 1500, 5e-5, all three). max_interpenetration is over the timed steps, relative to
// the inscribed radius; unconverged and handed-over steps are counted over the whole run.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <string_view>

#include <moreau/contact/detection/polyhedron_contacts.hpp>
#include <moreau/core/random.hpp>
#include <moreau/moreau.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>

namespace {

using moreau::vec3;
using moreau::quat;

vec3<double> random_unit(moreau::split_mix64& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * moreau::math::pi<double> * rng.uniform();
  const double rho = std::sqrt(1 - z * z);
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

struct pile_nlgs_config : moreau::defaults<double> {
  using shapes = moreau::shape_set<moreau::shapes::convex_polyhedron<double>>;
};
struct pile_config : pile_nlgs_config {
  using solver = moreau::solvers::automatic<>;
};
struct pile_accelerated_config : pile_nlgs_config {
  using solver = moreau::solvers::accelerated_gauss_seidel<>;
};

template <class Config> void pile(const char* name, std::size_t n, int steps, double dt) {
  constexpr double d = 1e-3;
  constexpr int timed = 100;
  moreau::world<Config> w{{.contact_law = {.friction = 0.4}}};
  const auto m = w.add_material({.density = 4100});
  const double half = 10 * d;
  w.add(moreau::boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, m);
  w.add(moreau::boundaries::plane<double>{.point = {-half, 0, 0}, .normal = {1, 0, 0}}, m);
  w.add(moreau::boundaries::plane<double>{.point = {half, 0, 0}, .normal = {-1, 0, 0}}, m);
  w.add(moreau::boundaries::plane<double>{.point = {0, -half, 0}, .normal = {0, 1, 0}}, m);
  w.add(moreau::boundaries::plane<double>{.point = {0, half, 0}, .normal = {0, -1, 0}}, m);
  moreau::split_mix64 rng(7);
  std::vector<moreau::shapes::convex_polyhedron<double>> grains;
  double reach = 0;  // the lattice spacing keeps bounding spheres apart and off the walls
  for (std::size_t i = 0; i < n; ++i) {
    grains.push_back(moreau::shapes::random_grain<double>(
        {.vertex_count = 20, .aspect_middle = 0.8, .aspect_short = 0.6, .equivalent_diameter = d}, 5000 + i));
    reach = std::max(reach, grains.back().bounding_radius());
  }
  const double spacing = 2.05 * reach;
  const int per_side = int(2 * half / spacing);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = int(i) % per_side, iy = int(i) / per_side % per_side, iz = int(i) / (per_side * per_side);
    w.add_body(grains[i], {.position = {-half + spacing * (ix + 0.5), -half + spacing * (iy + 0.5), spacing * (iz + 0.5)},
                           .orientation = quat<double>(Eigen::AngleAxis<double>(3.14159 * rng.uniform(), random_unit(rng))),
                           .material = m});
  }
  double mass = 0;
  for (const double im : w.bodies().inverse_mass) mass += 1 / im;
  double seconds = 0, detection = 0, solve_sweeps = 0, contact_sweeps = 0, contacts = 0, sweeps = 0, penetration = 0;
  int handed_over = 0, unconverged = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    const auto& r = w.step(dt);
    handed_over += r.solver.finished_by != moreau::solver_family::gauss_seidel;
    unconverged += !r.solver.converged;
    if (k < steps - timed) continue;
    seconds += r.total_seconds();
    detection += r.detection_seconds;
    solve_sweeps += r.solve_seconds - r.solver.check_seconds;
    const int nlgs_sweeps = r.solver.iterations - r.solver.admm_iterations - r.solver.newton_iterations;
    contact_sweeps += double(r.contacts) * nlgs_sweeps;
    contacts += double(r.contacts) / timed;
    sweeps += double(nlgs_sweeps) / timed;
    penetration = std::max(penetration, r.max_interpenetration);
  }
  const double settle = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("pile solver=%s bodies=%zu dt=%g contacts=%.0f ns_per_body_step=%.0f ns_per_contact_sweep=%.1f "
              "sweeps_per_step=%.1f detection_share=%.2f max_interpenetration=%.2e ke_over_mgd=%.2e "
              "handed_over_steps=%d unconverged_steps=%d settle_s=%.2f\n",
              name, n, dt, contacts, 1e9 * seconds / (double(n) * timed), 1e9 * solve_sweeps / contact_sweeps, sweeps,
              detection / seconds, penetration, w.kinetic_energy() / (mass * 9.81 * d), handed_over, unconverged, settle);
  std::fflush(stdout);
}

void piles(std::size_t n, int steps, double dt, std::string_view which) {
  if (which == "all" || which == "nlgs") pile<pile_nlgs_config>("nlgs", n, steps, dt);
  if (which == "all" || which == "automatic") pile<pile_config>("automatic", n, steps, dt);
  if (which == "all" || which == "accelerated") pile<pile_accelerated_config>("accelerated", n, steps, dt);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "pile") {
    piles(argc > 2 ? std::size_t(std::atol(argv[2])) : 1000, argc > 3 ? std::atoi(argv[3]) : 1500,
          argc > 4 ? std::atof(argv[4]) : 5e-5, argc > 5 ? argv[5] : "all");
    return 0;
  }
  std::vector<int> sizes{8, 20, 50};
  if (argc > 1) sizes = {std::atoi(argv[1])};
  using pose = moreau::contact::rigid_pose<double>;
  for (const int k : sizes) {
    moreau::split_mix64 rng(1000 + std::uint64_t(k));
    std::vector<moreau::shapes::convex_polyhedron<double>> grains;
    for (int g = 0; g < 16; ++g)
      grains.push_back(moreau::shapes::random_grain<double>(
          {.vertex_count = k, .aspect_middle = 0.8, .aspect_short = 0.6, .equivalent_diameter = 1e-3},
          std::uint64_t(k) * 100 + std::uint64_t(g)));
    struct pair_case {
      int a, b;
      pose pa, pb;
    };
    std::vector<pair_case> cases;
    double vertex_sum = 0;
    for (int i = 0; i < 1024; ++i) {
      pair_case c{int(rng.below(16)), int(rng.below(16)), {}, {}};
      c.pa.orientation = quat<double>(Eigen::AngleAxis<double>(3.14159 * rng.uniform(), random_unit(rng)));
      c.pb.orientation = quat<double>(Eigen::AngleAxis<double>(3.14159 * rng.uniform(), random_unit(rng)));
      const vec3<double> u = random_unit(rng);
      const auto& ga = grains[c.a];
      const auto& gb = grains[c.b];
      // touching distance along u by bisection: overlapping at t = 0, apart at t = ha + hb (the
      // support planes touch); the overlapping t form an interval, so the crossing is unique.
      const double ha = u.dot(c.pa.orientation * ga.support(c.pa.orientation.conjugate() * u));
      const double hb = -u.dot(c.pb.orientation * gb.support(c.pb.orientation.conjugate() * -u));
      double lo = 0, hi = ha + hb;
      for (int it = 0; it < 24; ++it) {
        const double mid = (lo + hi) / 2;
        c.pb.position = u * mid;
        const auto m = moreau::contact::collide_polyhedra(ga, c.pa, gb, c.pb, 0.0);
        bool overlap = false;
        if (m)
          for (int p = 0; p < m->point_count; ++p) overlap = overlap || m->points[p].gap < 0;
        (overlap ? lo : hi) = mid;
      }
      c.pb.position = u * (lo + 1e-3 * 0.02 * (2 * rng.uniform() - 1));
      vertex_sum += double(ga.vertex_count() + gb.vertex_count()) / 2;
      cases.push_back(c);
    }
    long contacts = 0, points = 0, calls = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    do {
      for (const auto& c : cases) {
        const auto m = moreau::contact::collide_polyhedra(grains[c.a], c.pa, grains[c.b], c.pb, 1e-5);
        if (m) ++contacts, points += m->point_count;
      }
      calls += long(cases.size());
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (elapsed < 0.5);
    std::printf("vertices=%.1f pairs_per_second=%.0f contact_fraction=%.3f mean_points=%.2f\n",
                vertex_sum / double(cases.size()), double(calls) / elapsed, double(contacts) / double(calls),
                contacts ? double(points) / double(contacts) : 0.0);
    std::fflush(stdout);
  }
  if (argc == 1) piles(1000, 1500, 5e-5, "all");
}
