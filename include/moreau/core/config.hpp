// SPDX-License-Identifier: MIT
// Build-wide macros of Moreau: assertions, empty-member compression, inlining hints.
// Per STYLE.md §5.6 rule 8 these are the only macros the library defines.
#pragma once

#include <cstdio>
#include <cstdlib>

/// `[[no_unique_address]]` where the compiler honours it: an empty policy member takes no bytes.
#if defined(_MSC_VER) && !defined(__clang__)
#define MOREAU_NO_UNIQUE_ADDRESS [[msvc::no_unique_address]]
#else
#define MOREAU_NO_UNIQUE_ADDRESS [[no_unique_address]]
#endif

/// Forces inlining of tiny hot kernels (the NLGS local update).
#if defined(_MSC_VER) && !defined(__clang__)
#define MOREAU_FORCE_INLINE __forceinline
#else
#define MOREAU_FORCE_INLINE inline __attribute__((always_inline))
#endif

namespace moreau::detail {
[[noreturn]] inline void assertion_failed(const char* expression, const char* file, int line) noexcept {
  std::fprintf(stderr, "moreau: internal assertion failed: %s (%s:%d)\n", expression, file, line);
  std::abort();
}
}  // namespace moreau::detail

/// Cheap internal invariant (never user input): on unless NDEBUG or MOREAU_DISABLE_ASSERT.
/// The release preset keeps assertions on in tests (STYLE.md §5.5: Box2D's cost split).
#if defined(NDEBUG) && !defined(MOREAU_ENABLE_ASSERT) || defined(MOREAU_DISABLE_ASSERT)
#define MOREAU_ASSERT(condition) ((void)0)
#else
#define MOREAU_ASSERT(condition) \
  ((condition) ? (void)0 : ::moreau::detail::assertion_failed(#condition, __FILE__, __LINE__))
#endif

/// O(n) consistency sweep, on only when MOREAU_ENABLE_VALIDATE is defined (the tests do).
#if defined(MOREAU_ENABLE_VALIDATE)
#define MOREAU_VALIDATE(condition) \
  ((condition) ? (void)0 : ::moreau::detail::assertion_failed(#condition, __FILE__, __LINE__))
#else
#define MOREAU_VALIDATE(condition) ((void)0)
#endif
