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

namespace {

struct cloud {
  std::vector<vec3<double>> x;
  std::vector<double> r;
};

// n spheres, centres uniform in the box [lo, lo + extent]³, radii uniform in [r_min, 4 r_min]
// (diameter ratio 4).
cloud random_cloud(split_mix64& rng, std::size_t n, double extent, const vec3<double>& lo, double r_min) {
  cloud c{std::vector<vec3<double>>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    c.x[i] = lo + extent * vec3<double>{rng.uniform(), rng.uniform(), rng.uniform()};
    c.r[i] = r_min * (1.0 + 3.0 * rng.uniform());
  }
  return c;
}

// Rebuilds the grid on the cloud and checks its candidates against all N(N−1)/2 pairs: every
// pair within the alert distance is a candidate, each candidate once. Returns the touching pairs.
std::size_t check_superset(contact::uniform_grid& grid, const cloud& c, double alert) {
  grid.rebuild(std::span<const vec3<double>>(c.x), std::span<const double>(c.r), alert);
  std::set<std::pair<std::uint32_t, std::uint32_t>> candidates;
  std::size_t reported = 0;
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    REQUIRE(i < j);
    candidates.insert({i, j});
    ++reported;
  });
  CHECK(reported == candidates.size());  // each candidate once
  std::size_t touching = 0, missed = 0;
  for (std::uint32_t i = 0; i < c.x.size(); ++i)
    for (std::uint32_t j = i + 1; j < c.x.size(); ++j)
      if ((c.x[i] - c.x[j]).norm() <= c.r[i] + c.r[j] + alert) {
        ++touching;
        missed += candidates.count({i, j}) == 0;
      }
  CAPTURE(alert, touching, candidates.size());
  CHECK(missed == 0);
  return touching;
}

}  // namespace

// The broad phase may report extra pairs but must never miss one whose bounding spheres
// come within the alert distance: checked against all N(N−1)/2 pairs on random
// polydisperse clouds (diameter ratio 4), dense and sparse, with negative coordinates.
TEST_CASE("uniform_grid candidates are a superset of the touching pairs", "[contact][broad_phase]") {
  split_mix64 rng(42);
  contact::uniform_grid grid;
  for (const double extent : {0.004, 0.02, 0.2}) {
    for (const double alert : {0.0, 1e-4}) {
      const cloud c = random_cloud(rng, 1500, extent, {-0.5 * extent, -0.5 * extent, -0.3 * extent}, 1e-4);
      CAPTURE(extent);
      const std::size_t touching = check_superset(grid, c, alert);
      // 5 cells a side fit the dense box, 25 and 250 (1.6e4 and 1.6e7 cells) do not.
      CHECK(grid.dense() == (extent == 0.004));
      if (extent == 0.004) CHECK(touching > 1000);  // the dense cloud really has contacts
    }
  }
}

// Stored densely (a bounded bed), every cell has its own slot: the candidates are exactly the
// pairs of bodies in the same or adjacent cells, no pair from a colliding far cell. A flat layer
// and a thin column (the shapes of a deposit and of a jet in the tube), the box one cell thick
// along the thin axes, so the neighbours outside it are skipped on every side.
TEST_CASE("uniform_grid stored densely reports exactly the pairs of neighbour cells", "[contact][broad_phase]") {
  split_mix64 rng(5);
  contact::uniform_grid grid;
  for (const vec3<double>& box : {vec3<double>{0.02, 0.02, 1e-3}, vec3<double>{8e-4, 8e-4, 0.3}}) {
    const std::size_t n = 1200;
    cloud c{std::vector<vec3<double>>(n), std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) {
      c.x[i] = vec3<double>{-0.3 + rng.uniform() * box.x(), 0.1 + rng.uniform() * box.y(), rng.uniform() * box.z()};
      c.r[i] = 1e-4 * (1.0 + 3.0 * rng.uniform());
    }
    CAPTURE(box.transpose());
    const std::size_t touching = check_superset(grid, c, 1e-5);
    CHECK(touching > 100);
    REQUIRE(grid.dense());
    const double h = grid.cell_size();
    const auto cell = [&](std::size_t i, int a) { return std::int64_t(std::floor(c.x[i][a] / h)); };
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected, reported;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        bool adjacent = true;
        for (int a = 0; a < 3; ++a) adjacent = adjacent && std::abs(cell(i, a) - cell(j, a)) <= 1;
        if (adjacent) expected.insert({i, j});
      }
    grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) { reported.insert({i, j}); });
    CHECK(reported == expected);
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
  const cloud c = random_cloud(rng, n, 0.01, vec3<double>::Zero(), 2e-4);
  contact::uniform_grid grid;
  grid.rebuild(std::span<const vec3<double>>(c.x), std::span<const double>(c.r), 0.0);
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
  const cloud c = random_cloud(rng, n, 0.004, vec3<double>::Zero(), 1e-4);
  const double cell = 2 * 4e-4 + 1e-5;  // ≥ the grid's cell: coarser groups, still contiguous runs
  const auto key = [&](std::size_t i) {
    return std::array<long, 3>{long(std::floor(c.x[i].x() / cell)), long(std::floor(c.x[i].y() / cell)),
                               long(std::floor(c.x[i].z() / cell))};
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  cloud sorted{std::vector<vec3<double>>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    sorted.x[i] = c.x[order[i]];
    sorted.r[i] = c.r[order[i]];
  }
  contact::uniform_grid grid;
  CHECK(check_superset(grid, sorted, 1e-5) > 1000);
}
