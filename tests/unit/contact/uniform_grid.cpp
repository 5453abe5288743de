// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <moreau/contact/detection/uniform_grid.hpp>
#include <moreau/core/random.hpp>

using namespace moreau;

// The broad phase may report extra pairs but must never miss one whose bounding spheres
// come within the alert distance: checked against all N(N−1)/2 pairs on random
// polydisperse clouds (diameter ratio 4), dense and sparse, with negative coordinates.
TEST_CASE("uniform_grid candidates are a superset of the touching pairs", "[contact][broad_phase]") {
  split_mix64 rng(42);
  contact::uniform_grid grid;
  for (const double extent : {0.004, 0.02, 0.2}) {
    for (const double alert : {0.0, 1e-4}) {
      const std::size_t n = 1500;
      std::vector<vec3<double>> x(n);
      std::vector<double> r(n);
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = {extent * (rng.uniform() - 0.5), extent * (rng.uniform() - 0.5), extent * (rng.uniform() - 0.3)};
        r[i] = 1e-4 * (1.0 + 3.0 * rng.uniform());  // diameters in [0.2, 0.8] mm: ratio 4
      }
      grid.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), alert);
      std::set<std::pair<std::uint32_t, std::uint32_t>> candidates;
      std::size_t reported = 0;
      grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
        REQUIRE(i < j);
        candidates.insert({i, j});
        ++reported;
      });
      CHECK(reported == candidates.size());  // each candidate once
      std::size_t touching = 0, missed = 0;
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
          if ((x[i] - x[j]).norm() <= r[i] + r[j] + alert) {
            ++touching;
            missed += candidates.count({i, j}) == 0;
          }
      CAPTURE(extent, alert, touching, candidates.size());
      CHECK(missed == 0);
      if (extent == 0.004) CHECK(touching > 1000);  // the dense cloud really has contacts
    }
  }
}

TEST_CASE("uniform_grid handles an empty set and a single body", "[contact][broad_phase]") {
  contact::uniform_grid grid;
  std::vector<vec3<double>> x;
  std::vector<double> r;
  grid.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), 0.0);
  int calls = 0;
  grid.for_each_candidate_pair([&](std::uint32_t, std::uint32_t) { ++calls; });
  CHECK(calls == 0);
  x.push_back({1e9, -1e9, 3});
  r.push_back(1.0);
  grid.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), 0.0);
  grid.for_each_candidate_pair([&](std::uint32_t, std::uint32_t) { ++calls; });
  CHECK(calls == 0);
}

// The query keeps per-bucket cursors; a second query after the same rebuild must not find
// them used up: same pairs, same order (the contact order, and so every result, depends on it).
TEST_CASE("uniform_grid repeats its candidate sequence on a second query", "[contact][broad_phase]") {
  split_mix64 rng(7);
  const std::size_t n = 2000;
  std::vector<vec3<double>> x(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = {0.01 * rng.uniform(), 0.01 * rng.uniform(), 0.01 * rng.uniform()};
    r[i] = 2e-4 * (1.0 + rng.uniform());
  }
  contact::uniform_grid grid;
  grid.rebuild(std::span<const vec3<double>>(x), std::span<const double>(r), 0.0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> first, second;
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) { first.emplace_back(i, j); });
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) { second.emplace_back(i, j); });
  CHECK(first.size() > 10 * n);
  CHECK(first == second);
  CHECK(std::is_sorted(first.begin(), first.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; }));  // i ascending
}

// Numbered cell by cell (as world::sort_bodies_spatially leaves them), consecutive bodies share
// a cell and the query reuses its bucket list: still a superset, each pair once.
TEST_CASE("uniform_grid candidates stay a superset when bodies are numbered cell by cell", "[contact][broad_phase]") {
  split_mix64 rng(11);
  const std::size_t n = 1500;
  std::vector<vec3<double>> x(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = {0.004 * rng.uniform(), 0.004 * rng.uniform(), 0.004 * rng.uniform()};
    r[i] = 1e-4 * (1.0 + 3.0 * rng.uniform());
  }
  const double cell = 2 * 4e-4 + 1e-5;  // ≥ the grid's cell: coarser groups, still contiguous runs
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto key = [&](std::size_t i) {
    return std::array<long, 3>{long(std::floor(x[i].x() / cell)), long(std::floor(x[i].y() / cell)),
                               long(std::floor(x[i].z() / cell))};
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<vec3<double>> xs(n);
  std::vector<double> rs(n);
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = x[order[i]];
    rs[i] = r[order[i]];
  }
  contact::uniform_grid grid;
  grid.rebuild(std::span<const vec3<double>>(xs), std::span<const double>(rs), 1e-5);
  std::set<std::pair<std::uint32_t, std::uint32_t>> candidates;
  std::size_t reported = 0;
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    REQUIRE(i < j);
    candidates.insert({i, j});
    ++reported;
  });
  CHECK(reported == candidates.size());
  std::size_t touching = 0, missed = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if ((xs[i] - xs[j]).norm() <= rs[i] + rs[j] + 1e-5) {
        ++touching;
        missed += candidates.count({i, j}) == 0;
      }
  CAPTURE(touching, candidates.size());
  CHECK(touching > 1000);
  CHECK(missed == 0);
}
