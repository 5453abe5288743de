// SPDX-License-Identifier: MIT
// Contact order policies of Gauss–Seidel sweeps. A random order each step (LMGC90 "quick
// scramble") avoids the bias of a fixed sweep direction in dense packings; the order is
// drawn from the solver's seed and the step index, so runs are reproducible.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <moreau/core/random.hpp>

namespace moreau::solvers::order {

/// Contacts in detection order (grid order): deterministic, cache friendly.
struct fixed {
  static constexpr bool is_shuffled = false;
  static constexpr bool is_coloured = false;
};

/// A fresh random permutation every step, from the solver's seed (tiled_shuffle below).
struct shuffled {
  static constexpr bool is_shuffled = true;
  static constexpr bool is_coloured = false;
};

/// Contacts grouped by colour, no two contacts of a colour sharing a body (contact_colouring.hpp):
/// a colour's local solves are independent, so threads share a colour and the result is the same
/// for any thread count. Within a colour the detection order is kept; the order of the colours
/// is drawn every step from the solver's seed.
struct coloured {
  static constexpr bool is_shuffled = false;
  static constexpr bool is_coloured = true;
};

/// Whether an order policy groups the contacts by colour (orders written before it say nothing).
template <class Order> inline constexpr bool is_coloured_v = requires { requires Order::is_coloured; };

/// Number of contacts in one tile of a shuffled order. A problem of at most this many
/// contacts gets one Fisher–Yates permutation of the detection order.
inline constexpr std::size_t shuffle_tile = 4096;

/// The random order of a shuffled sweep, local in memory. A plain permutation of a large
/// problem sends every contact to two random bodies, a cache miss each once the velocities
/// outgrow the cache; body order alone serializes the sweep instead (consecutive contacts share
/// body a, so each waits for the previous velocity update). So the contacts are sorted by body
/// (counting sort, O(n + N)), cut into tiles of `shuffle_tile` (a tile's records and bodies fit
/// in L2), and both the order of the tiles and the order within each tile are drawn at random
/// (benchmarks/README.md, "tiled shuffle"). Every contact still meets a random set of
/// neighbours before and after it, which is what the scramble is for.
template <class Item> class tiled_shuffle {
 public:
  /// Draws the order of `items`; `body(item)` is its body slot, below `body_count`. Up to
  /// `shuffle_tile` items it permutes them in place. Past that they stay where they are and
  /// order() lists them in the new order (sorted_by_body() says which).
  template <class BodyOf>
  void operator()(std::vector<Item>& items, std::size_t body_count, BodyOf&& body, split_mix64& rng) {
    const std::size_t n = items.size();
    tiled_ = false;
    if (n <= shuffle_tile) {
      moreau::shuffle(items.begin(), n, rng);
      return;
    }
    // The permutation is drawn on 4-byte indices (cache resident: 1.3 MB each at 3.2e5
    // contacts), and the items do not move: the caller reads them through order(), which saves
    // a gather of every 56-byte contact (a read at a random place of its tile and a write).
    start_.assign(body_count + 1, 0);
    body_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      body_[k] = static_cast<std::uint32_t>(body(items[k]));
      ++start_[body_[k] + 1];
    }
    for (std::size_t i = 1; i <= body_count; ++i) start_[i] += start_[i - 1];
    by_body_.resize(n);
    for (std::size_t k = 0; k < n; ++k) by_body_[start_[body_[k]]++] = static_cast<std::uint32_t>(k);

    // The fill left start_[b] at the end of body b's range: shift it back to the starts.
    for (std::size_t i = body_count; i > 0; --i) start_[i] = start_[i - 1];
    start_[0] = 0;

    const std::size_t tiles = (n + shuffle_tile - 1) / shuffle_tile;
    tile_order_.resize(tiles);
    for (std::size_t t = 0; t < tiles; ++t) tile_order_[t] = t;
    moreau::shuffle(tile_order_.begin(), tiles, rng);
    // The shuffle permutes body-order positions (a Fisher–Yates swap does not look at the
    // values, so the permutation is the one it drew on the item indices before).
    std::vector<std::uint32_t>& slot = body_;  // the body ids are no longer needed
    auto out = slot.begin();
    for (const std::size_t t : tile_order_) {
      const std::size_t first = t * shuffle_tile, size = std::min(shuffle_tile, n - first);
      for (std::size_t k = 0; k < size; ++k) out[std::ptrdiff_t(k)] = static_cast<std::uint32_t>(first + k);
      moreau::shuffle(out, size, rng);
      out += std::ptrdiff_t(size);
    }
    order_.resize(n);
    for (std::size_t k = 0; k < n; ++k) order_[k] = by_body_[slot[k]];
    tiled_ = true;
  }

  /// Past one tile, the k-th item of the new order is items[order()[k]].
  [[nodiscard]] std::span<const std::uint32_t> order() const noexcept { return order_; }

  /// Did the last call sort by body (more than `shuffle_tile` items)? Only then are order()
  /// and the two views below valid.
  [[nodiscard]] bool sorted_by_body() const noexcept { return tiled_; }
  /// Item k of the new order sat at body_slot()[k] in the list sorted by body.
  [[nodiscard]] std::span<const std::uint32_t> body_slot() const noexcept { return body_; }
  /// Body b's items took slots body_start()[b] .. body_start()[b + 1] of that list.
  [[nodiscard]] std::span<const std::uint32_t> body_start() const noexcept { return start_; }

 private:
  std::vector<std::uint32_t> start_;    // counts, then the start of each body in body order
  std::vector<std::uint32_t> body_;     // body of each item, then its slot in body order
  std::vector<std::uint32_t> by_body_;  // item indices in body order
  bool tiled_ = false;
  std::vector<std::size_t> tile_order_;
  std::vector<std::uint32_t> order_;    // item index of each position of the new order
};

}  // namespace moreau::solvers::order
