// SPDX-License-Identifier: MIT
// Software prefetch hints. Where a loop reads or writes entries at places it knows a few
// iterations ahead but the hardware cannot guess (a random place within a range larger than
// the cache), asking for the line early overlaps the misses instead of stalling on each.
// A hint only: no effect on results, and a no-op on compilers without the builtin.
#pragma once

namespace moreau {

namespace detail {
template <int ForWrite> inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, ForWrite, 3);
#else
  (void)p;
#endif
}
}  // namespace detail

/// The cache line holding p will be read soon.
inline void prefetch_for_read(const void* p) noexcept { detail::prefetch<0>(p); }

/// The cache line holding p will be written soon.
inline void prefetch_for_write(const void* p) noexcept { detail::prefetch<1>(p); }

}  // namespace moreau
