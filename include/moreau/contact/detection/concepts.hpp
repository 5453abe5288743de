// SPDX-License-Identifier: MIT
// Contract of a broad phase (DESIGN.md §1): from body centres and bounding radii, list
// candidate pairs. Candidates are a superset of the pairs whose bounding spheres come
// within the alert distance (tests/unit/contact/uniform_grid.cpp proves it by brute force).
//
// | Expression                            | Semantics                                              |
// |---------------------------------------|--------------------------------------------------------|
// | `bp.rebuild(centres, radii, alert)`   | index the bodies; O(N), no allocation once warmed up    |
// | `bp.for_each_candidate_pair(fn)`      | calls fn(i, j) once per candidate, i < j               |
#pragma once

#include <concepts>
#include <cstdint>
#include <span>

#include <moreau/core/math.hpp>

namespace moreau {
namespace detail {
struct pair_sink {
  void operator()(std::uint32_t, std::uint32_t) const noexcept {}
};
}  // namespace detail

template <class B>
concept BroadPhase = requires(B& b, const B& cb, std::span<const vec3<double>> x, std::span<const double> r) {
  b.rebuild(x, r, 0.0);
  cb.for_each_candidate_pair(detail::pair_sink{});
};

}  // namespace moreau
