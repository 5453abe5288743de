// SPDX-License-Identifier: MIT
// Compile-time type lists. A shape set is a type list of particle shapes: each shape type
// gets its own body arrays and pair kernels are generated for the pairs present.
#pragma once

#include <cstddef>
#include <type_traits>

namespace moreau {

template <class... Ts> struct type_list {
  static constexpr std::size_t size = sizeof...(Ts);
};

/// The particle shapes one world holds, e.g. shape_set<shapes::sphere<double>>.
template <class... Shapes> struct shape_set : type_list<Shapes...> {};

namespace detail {
template <class T, class List> struct contains;
template <class T, template <class...> class L, class... Ts>
struct contains<T, L<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};

template <class T, class List> struct index_of;
template <class T, template <class...> class L, class... Ts> struct index_of<T, L<Ts...>> {
  static constexpr std::size_t value = [] {
    std::size_t i = 0;
    bool found = false;
    ((found || (std::is_same_v<T, Ts> ? (found = true) : (++i, false))), ...);
    return found ? i : sizeof...(Ts);
  }();
};

template <std::size_t I, class List> struct at;
template <std::size_t I, template <class...> class L, class Head, class... Tail>
struct at<I, L<Head, Tail...>> : at<I - 1, L<Tail...>> {};
template <template <class...> class L, class Head, class... Tail> struct at<0, L<Head, Tail...>> {
  using type = Head;
};

template <class List> struct is_shape_set : std::false_type {};
template <class... Ts> struct is_shape_set<shape_set<Ts...>> : std::true_type {};
}  // namespace detail

/// True when List holds T.
template <class T, class List> inline constexpr bool contains_v = detail::contains<T, List>::value;
/// Position of T in List (List::size when absent).
template <class T, class List> inline constexpr std::size_t index_of_v = detail::index_of<T, List>::value;
/// The I-th type of List.
template <std::size_t I, class List> using at_t = typename detail::at<I, List>::type;
template <class List> inline constexpr bool is_shape_set_v = detail::is_shape_set<List>::value;

}  // namespace moreau
