// SPDX-License-Identifier: MIT
// Memory over a long run (issue #26): a pile of 400 polydisperse spheres settling in a box,
// 1e5 Moreau–Jean steps with the default Config (Coulomb friction, rotation, shuffled NLGS). The
// step reuses its work arrays, so once the contacts have been as many as they will be the
// resident size stays put. Resident set size (/proc/self/statm) after the first tenth of the run
// (the pile has landed), then its peak over the rest, sampled every 1e3 steps; the target is a
// growth ≤ 1 %. Prints one key=value line.
//   bench_memory [steps=100000]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include <moreau/moreau.hpp>

namespace {
// Resident set size of this process [bytes] (Linux).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE));
}
}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 100000;
  if (steps < 2000) {
    std::fprintf(stderr, "bench_memory: steps must be >= 2000\n");
    return 2;
  }
  moreau::world<moreau::defaults<double>> w{{.contact_law = {.friction = 0.4}}};
  const auto glass = w.add_material({.density = 2500});
  const double side = 12e-3;
  w.add(moreau::boundaries::plane<double>{}, glass);
  w.add(moreau::boundaries::plane<double>{.point = {-side / 2, 0, 0}, .normal = {1, 0, 0}}, glass);
  w.add(moreau::boundaries::plane<double>{.point = {side / 2, 0, 0}, .normal = {-1, 0, 0}}, glass);
  w.add(moreau::boundaries::plane<double>{.point = {0, -side / 2, 0}, .normal = {0, 1, 0}}, glass);
  w.add(moreau::boundaries::plane<double>{.point = {0, side / 2, 0}, .normal = {0, -1, 0}}, glass);
  moreau::split_mix64 rng(7);
  for (int k = 0; k < 400; ++k) {
    const int i = k % 5, j = (k / 5) % 5, l = k / 25;
    w.add_body(moreau::shapes::sphere<double>{0.8e-3 + 0.4e-3 * rng.uniform()},
               {.position = {2.4e-3 * (i - 2), 2.4e-3 * (j - 2), 1.2e-3 + 2.4e-3 * l}, .material = glass});
  }
  (void)resident_bytes();  // the reading's own stream buffers, faulted in before the first sample
  const auto t0 = std::chrono::steady_clock::now();
  const long warm_up = steps / 10;  // the pile has landed and its contacts are formed
  double warm = 0, peak = 0;
  std::size_t contacts_max = 0;
  for (long s = 0; s < steps; ++s) {
    w.step(1e-4);
    contacts_max = std::max(contacts_max, w.last_report().contacts);
    if (s + 1 == warm_up) warm = resident_bytes();
    if (s + 1 >= warm_up && (s + 1) % 1000 == 0) peak = std::max(peak, resident_bytes());
  }
  const double end = resident_bytes();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench=memory bodies=%zu steps=%ld contacts_end=%zu contacts_max=%zu rss_after_warm_up_kib=%.0f warm_up_steps=%ld "
              "rss_peak_kib=%.0f rss_end_kib=%.0f growth_percent=%.3f ke_end_j=%.3g wall_s=%.1f\n",
              w.body_count(), steps, w.last_report().contacts, contacts_max, warm / 1024, warm_up, peak / 1024, end / 1024,
              100 * (peak - warm) / warm, w.kinetic_energy(), seconds);
  return 0;
}
