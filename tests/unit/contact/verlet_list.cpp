// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include <moreau/contact/detection/verlet_list.hpp>
#include <moreau/core/random.hpp>

using namespace moreau;

namespace {
using pair_set = std::set<std::pair<std::uint32_t, std::uint32_t>>;

pair_set listed(const contact::verlet_list<>& list) {
  pair_set s;
  list.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    REQUIRE(i < j);
    s.insert({i, j});
  });
  return s;
}

// Pairs the list misses among those whose bounding spheres are within `alert` (brute force).
std::size_t missed(const pair_set& s, const std::vector<vec3<double>>& x, const std::vector<double>& r, double alert,
                   std::size_t* touching = nullptr) {
  std::size_t miss = 0, touch = 0;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j)
      if ((x[i] - x[j]).norm() <= r[i] + r[j] + alert) {
        ++touch;
        miss += s.count({i, j}) == 0;
      }
  if (touching) *touching = touch;
  return miss;
}
}  // namespace

// The reused list must stay a superset of the touching pairs while the bodies move: random
// jitter (relative motion), a common drift (a jet moving as a block: no rebuild needed), a
// growing alert distance, a radius change and a removal (slot renumbering). Every step is
// checked against all pairs; the list is rebuilt only when the validity bound says so.
TEST_CASE("verlet_list stays a superset of the touching pairs as bodies move", "[contact][broad_phase]") {
  split_mix64 rng(7);
  const std::size_t n = 800;
  std::vector<vec3<double>> x(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = {0.004 * (rng.uniform() - 0.5), 0.004 * (rng.uniform() - 0.5), 0.004 * rng.uniform()};
    r[i] = 1e-4 * (1.0 + 3.0 * rng.uniform());  // diameter ratio 4
  }
  contact::verlet_list<> list({.skin_factor = 0.3});
  const auto span_x = [&] { return std::span<const vec3<double>>(x); };
  const auto span_r = [&] { return std::span<const double>(r); };
  double alert = 1e-5;
  std::size_t total_missed = 0, touching_first = 0;
  for (int step = 0; step < 60; ++step) {
    // Jitter of 2 µm per step (relative motion), a drift of 50 µm per step (common).
    for (auto& p : x) p += vec3<double>(5e-5, -2e-5, 1e-5) + 2e-6 * vec3<double>(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    if (step == 30) alert = 2e-4;               // the alert distance grows beyond the skin (faster bodies)
    if (step == 40) r[17] *= 1.5;               // a body changes size
    if (step == 50) {                           // a removal by compaction: the last body fills slot 3
      x[3] = x.back();
      r[3] = r.back();
      x.pop_back();
      r.pop_back();
    }
    list.rebuild(span_x(), span_r(), alert);
    std::size_t touching = 0;
    total_missed += missed(listed(list), x, r, alert, &touching);
    if (step == 0) touching_first = touching;
  }
  CHECK(total_missed == 0);
  CHECK(touching_first > 500);       // a dense cloud: the test has pairs to miss
  CHECK(list.queries() == 60);
  CHECK(list.builds() >= 4);         // first, alert growth, radius change, removal
  CHECK(list.builds() <= 12);        // the drift alone never forces a build
}

// The pairs within alert, filtered from the list, come in ascending (i, j) whether the list was
// just built or built steps ago: the order a restart (a fresh list) and the uninterrupted run
// see is the same. Compared with a list rebuilt at every step from the same positions.
TEST_CASE("verlet_list lists its pairs in (i, j) order, however old the list", "[contact][broad_phase]") {
  split_mix64 rng(11);
  const std::size_t n = 400;
  std::vector<vec3<double>> x(n);
  std::vector<double> r(n, 1e-4);
  for (auto& p : x) p = {0.003 * rng.uniform(), 0.003 * rng.uniform(), 0.003 * rng.uniform()};
  contact::verlet_list<> kept({.skin_factor = 1.0});
  const double alert = 1e-5;
  const auto within = [&](const contact::verlet_list<>& list) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    list.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
      if ((x[i] - x[j]).norm() <= r[i] + r[j] + alert) pairs.emplace_back(i, j);
    });
    return pairs;
  };
  std::size_t compared = 0;
  for (int step = 0; step < 20; ++step) {
    for (auto& p : x) p += 1e-6 * vec3<double>(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    kept.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), alert);
    contact::verlet_list<> fresh({.skin_factor = 1.0});
    fresh.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), alert);
    const auto pairs = within(kept);
    CHECK(pairs == within(fresh));
    CHECK(std::is_sorted(pairs.begin(), pairs.end()));
    compared += pairs.size();
  }
  CHECK(kept.builds() == 1);  // the old list served every step
  CHECK(compared > 1000);
}

// A list built with skin 0 is rebuilt at every step and equals the distance-filtered grid.
TEST_CASE("verlet_list with no skin rebuilds every step", "[contact][broad_phase]") {
  std::vector<vec3<double>> x{{0, 0, 0}, {2.05e-3, 0, 0}, {5e-3, 0, 0}};
  std::vector<double> r{1e-3, 1e-3, 1e-3};
  contact::verlet_list<> list({.skin_factor = 0.0});
  list.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), 1e-4);
  CHECK(listed(list) == pair_set{{0, 1}});  // 0–1 within alert, 1–2 apart by 0.95 mm
  x[1].x() += 1e-9;
  list.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), 1e-4);
  CHECK(list.builds() == 2);
  std::vector<vec3<double>> none;
  std::vector<double> no_radius;
  list.rebuild(std::span<const vec3<double>>(none), std::span<const double>(no_radius), 0.0);
  CHECK(listed(list).empty());
}
