// SPDX-License-Identifier: MIT
// Compile-time type lists of <moreau/core/type_list.hpp>: contains_v, index_of_v, at_t, shape_set.
#include <moreau/core/type_list.hpp>

#include <catch2/catch.hpp>

#include <tuple>
#include <type_traits>

namespace {
struct sphere {};
struct polyhedron {};
struct cylinder {};
}  // namespace

using moreau::at_t;
using moreau::contains_v;
using moreau::index_of_v;
using moreau::shape_set;
using moreau::type_list;

TEST_CASE("type_list::size counts the types", "[core][type_list]") {
  STATIC_REQUIRE(type_list<>::size == 0);
  STATIC_REQUIRE(type_list<int>::size == 1);
  STATIC_REQUIRE(type_list<int, int, double>::size == 3);
}

TEST_CASE("contains_v tells whether a list holds a type", "[core][type_list]") {
  using list = type_list<sphere, polyhedron>;
  STATIC_REQUIRE(contains_v<sphere, list>);
  STATIC_REQUIRE(contains_v<polyhedron, list>);
  STATIC_REQUIRE_FALSE(contains_v<cylinder, list>);
  STATIC_REQUIRE_FALSE(contains_v<sphere, type_list<>>);
  // Exact match only: no decay, no base classes.
  STATIC_REQUIRE_FALSE(contains_v<const sphere, list>);
  STATIC_REQUIRE_FALSE(contains_v<sphere&, list>);
  // Any class template of types is a list, not only moreau's.
  STATIC_REQUIRE(contains_v<double, std::tuple<int, double>>);
}

TEST_CASE("index_of_v gives the first position, or size when absent", "[core][type_list]") {
  using list = type_list<sphere, polyhedron, sphere>;
  STATIC_REQUIRE(index_of_v<sphere, list> == 0);
  STATIC_REQUIRE(index_of_v<polyhedron, list> == 1);
  STATIC_REQUIRE(index_of_v<cylinder, list> == list::size);
  STATIC_REQUIRE(index_of_v<sphere, type_list<>> == 0);
  STATIC_REQUIRE(index_of_v<int, type_list<double, float, int>> == 2);
}

TEST_CASE("at_t gives the I-th type", "[core][type_list]") {
  using list = type_list<sphere, const polyhedron&, cylinder>;
  STATIC_REQUIRE(std::is_same_v<at_t<0, list>, sphere>);
  STATIC_REQUIRE(std::is_same_v<at_t<1, list>, const polyhedron&>);
  STATIC_REQUIRE(std::is_same_v<at_t<2, list>, cylinder>);
  // at_t and index_of_v are inverse.
  STATIC_REQUIRE(std::is_same_v<at_t<index_of_v<cylinder, list>, list>, cylinder>);
}

TEST_CASE("shape_set is a type list of shapes", "[core][type_list][shape_set]") {
  using shapes = shape_set<sphere, polyhedron>;
  STATIC_REQUIRE(shapes::size == 2);
  STATIC_REQUIRE(std::is_base_of_v<type_list<sphere, polyhedron>, shapes>);
  STATIC_REQUIRE(contains_v<sphere, shapes>);
  STATIC_REQUIRE_FALSE(contains_v<cylinder, shapes>);
  STATIC_REQUIRE(index_of_v<polyhedron, shapes> == 1);
  STATIC_REQUIRE(std::is_same_v<at_t<1, shapes>, polyhedron>);
  STATIC_REQUIRE(std::is_empty_v<shapes>);
}

TEST_CASE("is_shape_set_v recognises shape_set and nothing else", "[core][type_list][shape_set]") {
  STATIC_REQUIRE(moreau::is_shape_set_v<shape_set<sphere>>);
  STATIC_REQUIRE(moreau::is_shape_set_v<shape_set<>>);
  STATIC_REQUIRE_FALSE(moreau::is_shape_set_v<type_list<sphere>>);
  STATIC_REQUIRE_FALSE(moreau::is_shape_set_v<std::tuple<sphere>>);
  STATIC_REQUIRE_FALSE(moreau::is_shape_set_v<sphere>);
  STATIC_REQUIRE_FALSE(moreau::is_shape_set_v<int>);
}
