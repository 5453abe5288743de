// SPDX-License-Identifier: MIT
// Z-order (Morton) keys: the bits of three cell coordinates interleaved, so that sorting by
// the key visits space along a curve on which cells near in the order are near in space
// (Morton 1966). Used to number bodies so that spatial neighbours share cache lines.
#pragma once

#include <cstdint>

namespace moreau::math {

/// The 21 low bits of v spread to every third bit of the result.
[[nodiscard]] constexpr std::uint64_t spread_bits_by_3(std::uint64_t v) noexcept {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x001F00000000FFFFull;
  v = (v | v << 16) & 0x001F0000FF0000FFull;
  v = (v | v << 8) & 0x100F00F00F00F00Full;
  v = (v | v << 4) & 0x10C30C30C30C30C3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

/// Key of a point given in cell units (x, y, z ≥ 0; each truncated to a cell index and
/// clamped to [0, 2^21 − 1], and NaN taken as 0).
[[nodiscard]] constexpr std::uint64_t morton_key(double x, double y, double z) noexcept {
  auto cell = [](double c) {
    constexpr double top = double((1u << 21) - 1);
    return std::uint64_t(c >= 0 ? (c < top ? c : top) : 0.0);
  };
  return spread_bits_by_3(cell(x)) | spread_bits_by_3(cell(y)) << 1 | spread_bits_by_3(cell(z)) << 2;
}

}  // namespace moreau::math
