// SPDX-License-Identifier: MIT
// A small, portable random generator (SplitMix64, Steele et al. 2014). Every random choice
// of a run flows from one seed through it, and unlike std::shuffle or the std distributions
// its output is the same on every platform, so runs are reproducible bit for bit.
#pragma once

#include <cstdint>
#include <utility>

namespace moreau {

class split_mix64 {
 public:
  using result_type = std::uint64_t;
  explicit constexpr split_mix64(std::uint64_t seed = 1) noexcept : state_(seed) {}

  constexpr std::uint64_t operator()() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static constexpr std::uint64_t min() noexcept { return 0; }
  static constexpr std::uint64_t max() noexcept { return ~std::uint64_t(0); }

  /// Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() noexcept { return double((*this)() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-32 for n < 2^32).
  constexpr std::uint64_t below(std::uint64_t n) noexcept {
    __extension__ using wide = unsigned __int128;  // GCC/Clang extension; silences -Wpedantic
    return static_cast<std::uint64_t>((static_cast<wide>((*this)()) * n) >> 64);
  }

 private:
  std::uint64_t state_;
};

/// Fisher–Yates shuffle of [first, first + n) driven by split_mix64 (portable order).
template <class RandomIt> constexpr void shuffle(RandomIt first, std::uint64_t n, split_mix64& rng) noexcept {
  for (std::uint64_t i = n; i > 1; --i) {
    const std::uint64_t j = rng.below(i);
    using std::swap;
    swap(first[i - 1], first[j]);
  }
}

}  // namespace moreau
