// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <moreau/core/morton.hpp>

using moreau::math::morton_key;

TEST_CASE("Morton keys interleave x, y, z bits, x lowest", "[core][morton]") {
  CHECK(morton_key(1, 0, 0) == 1);
  CHECK(morton_key(0, 1, 0) == 2);
  CHECK(morton_key(0, 0, 1) == 4);
  CHECK(morton_key(2, 0, 0) == 8);
  CHECK(morton_key(3, 3, 3) == 63);
  CHECK(morton_key(5.9, 0.2, 0) == 0b1000001);  // cells 5 = 101b and 0: x bits land at 0 and 6
  const double top = double((1u << 21) - 1);
  CHECK(morton_key(top, top, top) == (std::uint64_t(1) << 63) - 1);
  // Out of range: clamped into the 21-bit cube, NaN and negatives at 0.
  CHECK(morton_key(1e30, 0, 0) == morton_key(top, 0, 0));
  CHECK(morton_key(-3, std::numeric_limits<double>::quiet_NaN(), 0) == 0);
}

TEST_CASE("Morton keys keep the cells of one octant together", "[core][morton]") {
  // Every cell of the 2x2x2 block at the origin comes before every cell of the next block.
  std::uint64_t first_block_max = 0, second_block_min = ~std::uint64_t(0);
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) {
        const std::uint64_t k = morton_key(x, y, z);
        if (x < 2) first_block_max = std::max(first_block_max, k);
        else second_block_min = std::min(second_block_min, k);
      }
  CHECK(first_block_max == 7);
  CHECK(second_block_min == 8);
}
