// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include <moreau/core/random.hpp>
#include <moreau/solvers/contact_order.hpp>

using namespace moreau;

namespace {
struct item {
  std::uint32_t body;
  std::uint32_t id;
  friend bool operator==(const item&, const item&) = default;
};

std::vector<item> random_items(std::size_t n, std::uint32_t bodies, std::uint64_t seed) {
  split_mix64 rng(seed);
  std::vector<item> v(n);
  for (std::uint32_t k = 0; k < n; ++k) v[k] = {std::uint32_t(rng.below(bodies)), k};
  return v;
}

constexpr auto body_of = [](const item& c) { return c.body; };
}  // namespace

TEST_CASE("tiled shuffle: up to one tile it is the plain Fisher-Yates permutation", "[solvers][order]") {
  auto a = random_items(solvers::order::shuffle_tile, 500, 3);
  auto b = a;
  split_mix64 r1(11), r2(11);
  solvers::order::tiled_shuffle<item> shuffle;
  shuffle(a, 500, body_of, r1);
  moreau::shuffle(b.begin(), b.size(), r2);
  CHECK(a == b);
  CHECK(!shuffle.sorted_by_body());  // no body order to lay a memory out by
}

TEST_CASE("tiled shuffle: a permutation made of whole tiles of the body order, each scrambled", "[solvers][order]") {
  constexpr std::size_t tile = solvers::order::shuffle_tile;
  const std::size_t n = 5 * tile + 123;  // 6 tiles, the last one partial
  const std::uint32_t bodies = 20000;
  const auto input = random_items(n, bodies, 5);

  // The body order the tiles are cut from: stable by body, so the rank of every item is known.
  auto sorted = input;
  std::stable_sort(sorted.begin(), sorted.end(), [](const item& x, const item& y) { return x.body < y.body; });
  std::vector<std::size_t> tile_of(n);
  for (std::size_t r = 0; r < n; ++r) tile_of[sorted[r].id] = r / tile;

  // Past one tile the items stay in place and order() lists the new order.
  auto in_place = input;
  split_mix64 rng(7);
  solvers::order::tiled_shuffle<item> shuffle;
  shuffle(in_place, bodies, body_of, rng);
  CHECK(in_place == input);
  REQUIRE(shuffle.order().size() == n);
  std::vector<item> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = input[shuffle.order()[k]];

  // Every item exactly once.
  std::vector<int> seen(n, 0);
  for (const item& c : out) ++seen[c.id];
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));

  // The output is 6 runs, one per tile, in a random order of tiles.
  std::vector<std::size_t> runs{tile_of[out[0].id]};
  for (std::size_t k = 1; k < n; ++k)
    if (tile_of[out[k].id] != tile_of[out[k - 1].id]) runs.push_back(tile_of[out[k].id]);
  REQUIRE(runs.size() == 6);
  auto tiles = runs;
  std::sort(tiles.begin(), tiles.end());
  CHECK(tiles == std::vector<std::size_t>{0, 1, 2, 3, 4, 5});
  CHECK(runs != tiles);  // 1 chance in 720 that a seed keeps the tiles in order; not this one

  // Within a tile the order is scrambled: consecutive items follow the body order about half
  // the time (a sorted tile would give 1, a random one 1/2).
  std::size_t ascending = 0;
  for (std::size_t k = 1; k < n; ++k) ascending += out[k].body >= out[k - 1].body;
  CHECK(double(ascending) / double(n - 1) == Approx(0.5).margin(0.02));

  // The views the world lays the contact memory out by: item k of the output sat at
  // body_slot()[k] of the stable body order, and body b's items fill body_start()[b] ..
  // body_start()[b + 1] of it.
  REQUIRE(shuffle.sorted_by_body());
  REQUIRE(shuffle.body_slot().size() == n);
  std::size_t slot_matches = 0;
  for (std::size_t k = 0; k < n; ++k) slot_matches += sorted[shuffle.body_slot()[k]] == out[k];
  CHECK(slot_matches == n);
  const auto start = shuffle.body_start();
  REQUIRE(start.size() == bodies + 1);
  CHECK(start[0] == 0);
  CHECK(start[bodies] == n);
  std::size_t in_range = 0;
  for (std::uint32_t b = 0; b < bodies; ++b)
    for (std::uint32_t r = start[b]; r < start[b + 1]; ++r) in_range += sorted[r].body == b;
  CHECK(in_range == n);

  // Reproducible from the seed, and a fresh state of the scratch buffers changes nothing.
  auto again = input;
  split_mix64 rng2(7);
  solvers::order::tiled_shuffle<item> other;
  other(again, bodies, body_of, rng2);
  CHECK(std::equal(other.order().begin(), other.order().end(), shuffle.order().begin(), shuffle.order().end()));
}
