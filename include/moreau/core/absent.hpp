// SPDX-License-Identifier: MIT
// absent<Tag>: the empty stand-in for a feature a configuration does not use (an orientation
// array without rotation, a tangent basis without friction). A distinct Tag per slot lets
// several absent members overlap under [[no_unique_address]] (STYLE.md §5.4, the GCC gotcha).
#pragma once

#include <type_traits>

namespace moreau {

template <class Tag> struct absent {
  friend constexpr bool operator==(absent, absent) noexcept { return true; }
};

/// Present<B, T, Tag>: T when the feature is on, an empty absent<Tag> when it is off.
template <bool IsPresent, class T, class Tag> using present_if = std::conditional_t<IsPresent, T, absent<Tag>>;

}  // namespace moreau
