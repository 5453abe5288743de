// SPDX-License-Identifier: MIT
// Broad phase on a uniform cell grid. Memory stays O(N) and the domain is unbounded (a
// spreading jet): the cells are stored densely in their bounding box when that box has at most
// twice as many cells as the hash table would have buckets (a bed, a column in the tube), and
// as a hash table otherwise.
//
// Design: cell size c = 2 r_max + alert, so two bodies that may touch lie in the same or in
// adjacent cells. Each step: cell of every centre → bucket (its index in the box, or a hash of
// the 3 integer cell coordinates in a table of 2^k ≥ 2N buckets) → counting sort of bodies by
// bucket (O(N), arrays reused, no allocation once warmed up). In the box each cell is its own
// bucket, so a query sees no body of a far cell, and the neighbours along x are side by side:
// on the bench_step layers the candidates per body drop from 25.9 / 27.0 / 29.1 (hashed) to
// 19.5 / 22.5 / 23.2 at 1e3 / 1e4 / 1e5 bodies, and the table at 1e5 from 2^18 buckets (3.1 MB,
// past the 1 MB L2) to 72 828 cells (0.87 MB). A query visits the 27 neighbour cells of body i,
// skips buckets already visited (hashed, two cells may share a bucket: a per-bucket stamp makes
// the test O(1)), and reports j > i; the next body of the same cell reuses the list of visited
// buckets. Hash collisions only add candidates, never lose one.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <moreau/contact/detection/concepts.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

class uniform_grid {
 public:
  struct parameters {
    double cell_size_factor = 1.0;  ///< cell edge in units of 2 r_max + alert, ≥ 1; larger = fewer cells, more candidates [-]
  };

  uniform_grid() = default;
  explicit uniform_grid(parameters p) : params_(p) {}

  template <std::floating_point T>
  void rebuild(std::span<const vec3<T>> centres, std::span<const T> radii, T alert) {
    const std::size_t n = centres.size();
    T r_max = T(0);
    for (const T r : radii) r_max = std::max(r_max, r);
    cell_size_ = double(2 * r_max + alert) * std::max(1.0, params_.cell_size_factor);
    if (!(cell_size_ > 0.0)) cell_size_ = 1.0;
    const double inv_cell = 1.0 / cell_size_;

    cell_.resize(n);
    bucket_of_.resize(n);
    sorted_.resize(n);
    std::array<std::int64_t, 3> low{0, 0, 0}, high{0, 0, 0};
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<std::int64_t, 3> c{cell_coordinate(double(centres[i].x()) * inv_cell),
                                          cell_coordinate(double(centres[i].y()) * inv_cell),
                                          cell_coordinate(double(centres[i].z()) * inv_cell)};
      cell_[i] = c;
      for (int a = 0; a < 3; ++a) {
        low[a] = i == 0 ? c[a] : std::min(low[a], c[a]);
        high[a] = i == 0 ? c[a] : std::max(high[a], c[a]);
      }
    }
    // A box of cells no larger than the hash table it replaces is stored densely: each cell its
    // own slot (no two cells share a bucket, so no foreign candidates), and the x-neighbours of
    // a cell side by side. Otherwise (a spreading jet) the cells are hashed.
    const std::size_t buckets = std::bit_ceil(std::max<std::size_t>(2 * n, 16));
    const std::uint64_t limit = 2 * buckets;
    std::uint64_t box = 1;
    for (int a = 0; a < 3; ++a) {
      const auto extent = static_cast<std::uint64_t>(high[a] - low[a]) + 1;  // clamped cells: no overflow
      extent_[a] = extent;
      box = extent > limit || box > limit / extent ? limit + 1 : box * extent;
    }
    dense_ = n > 0 && box <= limit;
    low_ = low;
    const std::size_t slots = dense_ ? static_cast<std::size_t>(box) : buckets;
    mask_ = buckets - 1;
    slot_.assign(slots + 1, bucket_slot{});
    query_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      bucket_of_[i] = dense_ ? dense_index(cell_[i]) : bucket(cell_[i]);
      ++slot_[bucket_of_[i]].start;  // the count, until the prefix sum below
    }
    // Counting sort. The fill runs backwards from each bucket's end, so a bucket lists its
    // bodies ascending and every cursor is left at its bucket's start, ready for the query.
    std::uint32_t sum = 0;
    for (bucket_slot& s : slot_) {
      const std::uint32_t count = s.start;
      s.start = sum;
      sum += count;
      s.cursor = sum;
    }
    for (std::size_t i = n; i-- > 0;) sorted_[--slot_[bucket_of_[i]].cursor] = static_cast<std::uint32_t>(i);
    cursors_at_start_ = true;
  }

  /// fn(i, j) for every candidate pair, i < j; each pair once. Bodies i ascending; for each,
  /// the buckets of its 27 neighbour cells in (dx, dy, dz) order, each bucket's bodies j > i
  /// ascending.
  template <class Fn> void for_each_candidate_pair(Fn&& fn) const {
    const std::size_t n = cell_.size();
    if (!cursors_at_start_)
      for (bucket_slot& s : slot_) s.cursor = s.start;
    cursors_at_start_ = false;
    // Non-empty buckets around the current cell, first visit kept. Bodies of one cell share it,
    // and the spatial numbering (world::sort_bodies_spatially) makes them consecutive.
    std::array<std::uint32_t, 27> visit{};
    std::size_t visits = 0;
    bool have_cell = false;
    std::array<std::int64_t, 3> current{};
    for (std::size_t i = 0; i < n; ++i) {
      const auto& c = cell_[i];
      if (!have_cell || c != current) {
        have_cell = true;
        current = c;
        visits = 0;
        if (dense_) {
          // Neighbours outside the box hold no body; inside, each cell is its own slot.
          const std::array<std::int64_t, 3> x{c[0] - low_[0], c[1] - low_[1], c[2] - low_[2]};
          const auto inside = [&](int a, int d) {
            return x[a] + d >= 0 && static_cast<std::uint64_t>(x[a] + d) < extent_[a];
          };
          const auto stride_y = static_cast<std::int64_t>(extent_[0]);
          const auto stride_z = static_cast<std::int64_t>(extent_[0] * extent_[1]);
          const auto centre = static_cast<std::int64_t>(dense_index(c));
          for (int dx = -1; dx <= 1; ++dx)
            if (inside(0, dx))
              for (int dy = -1; dy <= 1; ++dy)
                if (inside(1, dy))
                  for (int dz = -1; dz <= 1; ++dz)
                    if (inside(2, dz)) {
                      const auto b = static_cast<std::uint32_t>(centre + dx + dy * stride_y + dz * stride_z);
                      if (slot_[b].start != slot_[b + 1].start) visit[visits++] = b;
                    }
        } else {
          const std::uint32_t stamp = ++query_;
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dz = -1; dz <= 1; ++dz) {
                const std::uint32_t b = bucket({c[0] + dx, c[1] + dy, c[2] + dz});
                bucket_slot& s = slot_[b];
                if (s.stamp == stamp) continue;
                s.stamp = stamp;
                if (s.start != slot_[b + 1].start) visit[visits++] = b;
              }
        }
      }
      // A bucket lists its bodies in ascending order and i only grows, so its entries j ≤ i
      // are a prefix that a cursor skips once for the whole query, not once per visit: this
      // halves the entries read, and yields the same pairs in the same order.
      const auto ii = static_cast<std::uint32_t>(i);
      for (std::size_t v = 0; v < visits; ++v) {
        const std::uint32_t b = visit[v];
        const std::uint32_t end = slot_[b + 1].start;
        std::uint32_t k = slot_[b].cursor;
        while (k < end && sorted_[k] <= ii) ++k;
        slot_[b].cursor = k;
        for (; k < end; ++k) fn(ii, sorted_[k]);
      }
    }
  }

  [[nodiscard]] double cell_size() const noexcept { return cell_size_; }
  /// Whether the last rebuild stored the cells densely in their bounding box (true) or hashed them.
  [[nodiscard]] bool dense() const noexcept { return dense_; }

 private:
  static std::int64_t cell_coordinate(double x) noexcept {
    // Clamp so that a far-away body cannot overflow the integer cell index.
    return static_cast<std::int64_t>(std::floor(std::clamp(x, -4.0e15, 4.0e15)));
  }
  [[nodiscard]] std::uint32_t dense_index(const std::array<std::int64_t, 3>& c) const noexcept {
    const auto x = static_cast<std::uint64_t>(c[0] - low_[0]), y = static_cast<std::uint64_t>(c[1] - low_[1]),
               z = static_cast<std::uint64_t>(c[2] - low_[2]);
    return static_cast<std::uint32_t>(x + extent_[0] * (y + extent_[1] * z));
  }
  [[nodiscard]] std::uint32_t bucket(const std::array<std::int64_t, 3>& c) const noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    h ^= h >> 29;
    return static_cast<std::uint32_t>(h & mask_);
  }

  parameters params_{};
  double cell_size_ = 1.0;
  std::uint64_t mask_ = 0;
  bool dense_ = false;                        // cells stored densely in the box low_ + [0, extent_)
  std::array<std::int64_t, 3> low_{};
  std::array<std::uint64_t, 3> extent_{};
  std::vector<std::array<std::int64_t, 3>> cell_;
  std::vector<std::uint32_t> bucket_of_;
  // What a query reads of one bucket, side by side: its first entry in sorted_ (the next
  // slot's start is its end), the first entry not yet passed by i, and its visit mark. A
  // neighbour cell hashes to a random bucket, and with three separate arrays each of these
  // was a cache miss of its own; one 12-byte slot makes it one line (benchmarks/README.md).
  // cursor and stamp are scratch (mutable: a const query only touches them).
  struct bucket_slot {
    std::uint32_t start = 0;
    std::uint32_t cursor = 0;
    std::uint32_t stamp = 0;
  };
  mutable std::vector<bucket_slot> slot_;
  std::vector<std::uint32_t> sorted_;
  mutable std::uint32_t query_ = 0;
  mutable bool cursors_at_start_ = false;
};

static_assert(BroadPhase<uniform_grid>);

}  // namespace moreau::contact
