// SPDX-License-Identifier: MIT
// Polyhedron–polyhedron narrow phase throughput (SAT over faces and Gauss-map-pruned edge
// pairs + face clipping, polyhedron_contacts.hpp) for random garnet-like grains at about 8, 20
// and 50 vertices, on random poses at touching distance (found by bisection along a random direction) ± 2 % of
// the equivalent diameter d = 1 mm, alert 1 % of d.
// One line per size:  vertices=… pairs_per_second=… contact_fraction=… mean_points=…
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <moreau/contact/detection/polyhedron_contacts.hpp>
#include <moreau/core/random.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>

namespace {

using moreau::vec3;
using moreau::quat;

vec3<double> random_unit(moreau::split_mix64& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * moreau::math::pi<double> * rng.uniform();
  const double rho = std::sqrt(1 - z * z);
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

}  // namespace

int main(int argc, char** argv) {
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
}
