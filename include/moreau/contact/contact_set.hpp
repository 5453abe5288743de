// SPDX-License-Identifier: MIT
// The persistent contact set (DESIGN.md §1): what the contacts of one step leave for the next,
// for every shape. An entry is keyed by (body slot a, partner), the partner being body slot
// b > a or a wall key, and holds what the world's law carries over (`Memory`: impulse and
// tangent for a warm start, a compliant law's spring history, a manifold point's anchor).
//
//   this step:  lay_out_in_order(n) or lay_out_by_body(...) or clear() + push_back(), then
//               each record writes its entry (operator[])
//   next step:  index(N) builds the lookup by body a; find(a, partner, rank) or of_body(a)
//   bodies renumbered (removal, spatial sort): renumber(new_slot, ...) keeps the entries of the
//               kept bodies, turned to the view of their new first body where a pair's order flips
//
// Two layouts. In record order the lookup is a CSR by body a (a counting sort, O(contacts)).
// In body order (the shuffled sweep sorted the contacts by body, solvers/contact_order.hpp) each
// record writes its entry at its slot of that order, so a body's entries lie side by side and
// the lookup reads neighbouring entries; a slot whose detected contact the law left out is empty.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace moreau::io {
struct checkpoint_access;  // io/checkpoint.hpp
}  // namespace moreau::io

namespace moreau::contact {

template <class Memory> class contact_set {
  friend struct moreau::io::checkpoint_access;

 public:
  /// The partner of an empty slot; no body or wall has it.
  static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();

  struct entry {
    std::uint32_t a;        ///< body slot
    std::uint32_t partner;  ///< body slot b > a, or a wall key (wall_set::wall_bit set)
    Memory memory;
  };

  // ---- this step's entries ----------------------------------------------------------

  /// One entry per record, slot k for record k.
  void lay_out_in_order(std::size_t count) {
    entries_.resize(count);
    by_body_ = false;
  }
  /// Entries in body order: body a owns slots start[a] .. start[a + 1] of `size`; the slots of
  /// `unused` stay empty.
  void lay_out_by_body(std::span<const std::uint32_t> start, std::size_t size, std::span<const std::uint32_t> unused) {
    entries_.resize(size);
    for (const std::uint32_t k : unused) entries_[k].partner = empty;
    start_.assign(start.begin(), start.end());
    by_body_ = true;
  }
  /// No entry yet, in record order (then push_back).
  void clear() noexcept {
    entries_.clear();
    by_body_ = false;
  }
  void push_back(const entry& e) { entries_.push_back(e); }

  [[nodiscard]] entry& operator[](std::size_t slot) noexcept { return entries_[slot]; }
  [[nodiscard]] const entry& operator[](std::size_t slot) const noexcept { return entries_[slot]; }
  [[nodiscard]] const entry* data() const noexcept { return entries_.data(); }
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  [[nodiscard]] bool empty_set() const noexcept { return entries_.empty(); }
  [[nodiscard]] bool laid_out_by_body() const noexcept { return by_body_; }

  // ---- last step's entries, looked up ------------------------------------------------

  /// The lookup by body a for `body_count` bodies. In body order the layout is the index (bodies
  /// added since have no entry); in record order a CSR of entry indices is built.
  void index(std::size_t body_count) {
    if (by_body_) {
      if (start_.size() < body_count + 1) start_.resize(body_count + 1, start_.back());
      return;
    }
    start_.assign(body_count + 2, 0);
    for (const entry& e : entries_) ++start_[e.a + 2];
    for (std::size_t i = 2; i < body_count + 2; ++i) start_[i] += start_[i - 1];
    sorted_.resize(entries_.size());
    for (std::uint32_t k = 0; k < entries_.size(); ++k) sorted_[start_[entries_[k].a + 1]++] = k;
  }

  /// Body a's first entry with this partner, or null. `rank`: the contact's place among a's
  /// contacts of this step, when known: a body whose contacts persist lists them in the same
  /// order at both steps, so in body order that entry is tried first (the same result as the scan).
  [[nodiscard]] const entry* find(std::uint32_t a, std::uint32_t partner, std::uint32_t rank = 0) const noexcept {
    if (by_body_) {
      const std::uint32_t begin = start_[a], end = start_[a + 1];
      if (begin + rank < end && entries_[begin + rank].partner == partner) return &entries_[begin + rank];
      for (std::uint32_t k = begin; k < end; ++k)
        if (entries_[k].partner == partner) return &entries_[k];
      return nullptr;
    }
    for (std::uint32_t k = start_[a]; k < start_[a + 1]; ++k) {
      const entry& e = entries_[sorted_[k]];
      if (e.partner == partner) return &e;
    }
    return nullptr;
  }

  /// fn(k, entry) for every entry k of body a (record order: in the order they were written).
  template <class Fn> void for_each_of_body(std::uint32_t a, Fn&& fn) const {
    for (std::uint32_t i = start_[a]; i < start_[a + 1]; ++i) {
      const std::uint32_t k = by_body_ ? i : sorted_[i];
      fn(k, entries_[k]);
    }
  }

  /// Body a's first slot in body order (for prefetching the entry find() tries first).
  [[nodiscard]] std::uint32_t first_slot(std::uint32_t a) const noexcept { return start_[a]; }

  // ---- bodies renumbered ---------------------------------------------------------------

  /// After the body slots changed (new_slot[old] = new, or `removed`): the entries follow their
  /// bodies, those of removed bodies and empty slots are dropped, and a pair whose order flips
  /// (b < a now) is turned by `seen_from_partner(entry&)` to the view of its new first body
  /// (detection lists a pair as (i, j), i < j). The set is left in record order.
  template <class SeenFromPartner>
  void renumber(std::span<const std::uint32_t> new_slot, std::uint32_t removed, std::uint32_t wall_bit,
                SeenFromPartner&& seen_from_partner) {
    std::size_t w = 0;
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      entry e = entries_[k];
      if (e.partner == empty) continue;
      const std::uint32_t a = new_slot[e.a];
      if (a == removed) continue;
      e.a = a;
      if (!(e.partner & wall_bit)) {
        const std::uint32_t b = new_slot[e.partner];
        if (b == removed) continue;
        e.partner = b;
        if (b < a) seen_from_partner(e);
      }
      entries_[w++] = e;
    }
    entries_.resize(w);
    by_body_ = false;
  }

 private:
  std::vector<entry> entries_;
  std::vector<std::uint32_t> start_;   // first entry (by body) or first index into sorted_ (CSR) of each body
  std::vector<std::uint32_t> sorted_;  // CSR: entry indices by body a
  bool by_body_ = false;
};

}  // namespace moreau::contact
