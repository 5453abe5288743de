// SPDX-License-Identifier: MIT
// Contract of a time integrator (DESIGN.md §2). An event-capturing integrator works at
// velocity level with impulses (non-smooth laws); an explicit one with forces (compliant
// laws, issue #4). The world's step calls the integrator's stages around detection and solve.
//
// | Expression                          | Semantics                                         |
// |-------------------------------------|---------------------------------------------------|
// | `I::category`                       | integrator_category                               |
// | `I::parameters`                     | runtime numbers (an aggregate)                    |
// | `I::validate(params, where)`        | throws moreau::error naming a bad parameter       |
#pragma once

#include <concepts>
#include <string_view>

namespace moreau {

enum class integrator_category { event_capturing, explicit_force };

namespace detail {
template <class I> concept declares_category = requires(const typename I::parameters& p, std::string_view w) {
  { I::category } -> std::convertible_to<integrator_category>;
  I::validate(p, w);
};
}  // namespace detail

template <class I> concept Integrator = detail::declares_category<I>;

}  // namespace moreau
