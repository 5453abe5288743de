// SPDX-License-Identifier: MIT
// OpenMP, optional: the pragmas below expand to OpenMP directives when the translation unit is
// compiled with it (-fopenmp, CMake MOREAU_ENABLE_OPENMP) and to nothing otherwise, so a build
// without OpenMP has no unknown pragmas, no threads and the same numbers. Code that runs in
// parallel with them gives the same results for any thread count: work is split so that no two
// threads write the same value, and sums are taken over fixed chunks in a fixed order
// (parallel_chunk), never by a reduction whose order depends on the threads.
#pragma once

#include <cstddef>

#if defined(_OPENMP)
#include <omp.h>
#define MOREAU_OMP(directive) _Pragma(MOREAU_OMP_STRING(omp directive))
#define MOREAU_OMP_STRING(x) #x
#else
#define MOREAU_OMP(directive)
#endif

namespace moreau {

/// Whether this translation unit was compiled with OpenMP.
inline constexpr bool has_openmp =
#if defined(_OPENMP)
    true;
#else
    false;
#endif

/// Threads a parallel region would use now (1 without OpenMP).
[[nodiscard]] inline int available_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Threads of the team running the calling code: 1 outside a parallel region or without OpenMP.
[[nodiscard]] inline int team_size() noexcept {
#if defined(_OPENMP)
  return omp_get_num_threads();
#else
  return 1;
#endif
}

/// Sets the threads of the following parallel regions (ignored without OpenMP).
inline void set_threads(int threads) noexcept {
#if defined(_OPENMP)
  omp_set_num_threads(threads < 1 ? 1 : threads);
#else
  (void)threads;
#endif
}

/// Items per chunk of a deterministic parallel sum: each chunk is summed in item order, and the
/// chunks' sums are added in chunk order, whatever thread took which chunk.
inline constexpr std::size_t parallel_chunk = 2048;

/// Below this many items a loop stays on one thread: a parallel region and its barriers cost
/// microseconds, more than a short loop (benchmarks/README.md, "Threads"). Only speed depends
/// on it, never a number.
inline constexpr std::size_t parallel_minimum = 8192;

[[nodiscard]] constexpr std::size_t chunk_count(std::size_t n) noexcept {
  return (n + parallel_chunk - 1) / parallel_chunk;
}

/// Items [first, last) of chunk `chunk` of n items.
struct chunk_bounds {
  std::size_t first, last;
};
[[nodiscard]] constexpr chunk_bounds chunk_of(std::size_t chunk, std::size_t n) noexcept {
  const std::size_t first = chunk * parallel_chunk;
  return {first, n < first + parallel_chunk ? n : first + parallel_chunk};
}

}  // namespace moreau
