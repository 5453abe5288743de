// SPDX-License-Identifier: MIT
// moreau::error and the require_* helpers of <moreau/core/error.hpp>.
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

#include <catch2/catch.hpp>

#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

namespace {

constexpr const char* where = "moreau::world::add_body";

// Catches the moreau::error thrown by f and returns it; fails the test if none is thrown.
template <class F>
moreau::error caught(F&& f) {
  try {
    f();
  } catch (const moreau::error& e) {
    return e;
  }
  FAIL("no moreau::error was thrown");
  return moreau::error("", "", "");
}

// Counts how often it is formatted, to check that require() formats only on failure.
struct counted_value {
  int* formatted;
  friend std::ostream& operator<<(std::ostream& os, const counted_value& v) {
    ++*v.formatted;
    return os << "counted";
  }
};

}  // namespace

TEST_CASE("moreau::error composes 'where: what (got value)'", "[core][error]") {
  const moreau::error e(where, "radius must be finite and > 0", "-0.001");
  CHECK(std::string(e.what()) == "moreau::world::add_body: radius must be finite and > 0 (got -0.001)");
  CHECK(e.where() == where);
  CHECK(e.what_is_wrong() == "radius must be finite and > 0");
  CHECK(e.value() == "-0.001");
}

TEST_CASE("moreau::error without a value leaves out '(got ...)'", "[core][error]") {
  const moreau::error e(where, "the world holds no shape set", "");
  CHECK(std::string(e.what()) == "moreau::world::add_body: the world holds no shape set");
  CHECK(e.value().empty());
}

TEST_CASE("moreau::error is a std::runtime_error", "[core][error]") {
  CHECK_THROWS_AS(throw moreau::error(where, "bad", "1"), std::runtime_error);
  CHECK_THROWS_WITH(throw moreau::error(where, "bad", "1"), "moreau::world::add_body: bad (got 1)");
}

TEST_CASE("require_positive refuses zero, negatives and non-finite values", "[core][error]") {
  CHECK_THROWS_AS(moreau::require_positive(-1.0, where, "radius"), moreau::error);
  CHECK_THROWS_AS(moreau::require_positive(0.0, where, "radius"), moreau::error);
  CHECK_THROWS_AS(moreau::require_positive(-0.0, where, "radius"), moreau::error);
  CHECK_THROWS_AS(moreau::require_positive(std::numeric_limits<double>::quiet_NaN(), where, "radius"),
                  moreau::error);
  CHECK_THROWS_AS(moreau::require_positive(std::numeric_limits<double>::infinity(), where, "radius"),
                  moreau::error);
  CHECK_THROWS_AS(moreau::require_positive(-1.0f, where, "radius"), moreau::error);

  const moreau::error e = caught([] { moreau::require_positive(-1.0, where, "radius"); });
  CHECK(std::string(e.what()) == "moreau::world::add_body: radius must be finite and > 0 (got -1)");
  CHECK(e.where() == where);
  CHECK(e.value() == "-1");

  const moreau::error nan = caught([] {
    moreau::require_positive(std::numeric_limits<double>::quiet_NaN(), where, "radius");
  });
  CHECK_THAT(nan.value(), Catch::Matchers::Contains("nan", Catch::CaseSensitive::No));
}

TEST_CASE("require_positive accepts small positive values", "[core][error]") {
  CHECK_NOTHROW(moreau::require_positive(1e-3, where, "radius"));
  CHECK_NOTHROW(moreau::require_positive(1e-3f, where, "radius"));
  CHECK_NOTHROW(moreau::require_positive(std::numeric_limits<double>::denorm_min(), where, "radius"));
}

// Shortest round-trip text: exact (reads back to the same double) and readable.
TEST_CASE("the offending value is printed exactly, in its shortest form", "[core][error]") {
  const moreau::error e = caught([] { moreau::require_positive(-0.1, where, "radius"); });
  CHECK(e.value() == "-0.1");
  CHECK(std::stod(e.value()) == -0.1);
  const moreau::error tiny = caught([] { moreau::require_positive(-0.1 - 1e-17 * 3, where, "radius"); });
  CHECK(std::stod(tiny.value()) == -0.1 - 1e-17 * 3);
}

TEST_CASE("require_in_range accepts the closed interval and refuses the rest", "[core][error]") {
  CHECK_NOTHROW(moreau::require_in_range(0.5, 0.0, 1.0, where, "restitution"));
  CHECK_NOTHROW(moreau::require_in_range(0.0, 0.0, 1.0, where, "restitution"));
  CHECK_NOTHROW(moreau::require_in_range(1.0, 0.0, 1.0, where, "restitution"));
  CHECK_THROWS_AS(moreau::require_in_range(-1e-12, 0.0, 1.0, where, "restitution"), moreau::error);
  CHECK_THROWS_AS(moreau::require_in_range(std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0, where, "restitution"),
                  moreau::error);

  const moreau::error e = caught([] { moreau::require_in_range(1.5, 0.0, 1.0, where, "restitution"); });
  CHECK(std::string(e.what()) == "moreau::world::add_body: restitution must lie in [0, 1] (got 1.5)");
  CHECK(e.what_is_wrong() == "restitution must lie in [0, 1]");
  CHECK(e.value() == "1.5");
}

TEST_CASE("require formats the value only when it fails", "[core][error]") {
  int formatted = 0;
  CHECK_NOTHROW(moreau::require(true, where, "never", counted_value{&formatted}));
  CHECK(formatted == 0);
  CHECK_THROWS_WITH(moreau::require(false, where, "always", counted_value{&formatted}),
                    "moreau::world::add_body: always (got counted)");
  CHECK(formatted == 1);
}

TEST_CASE("require prints a 3-vector as (x, y, z)", "[core][error]") {
  const moreau::vec3<double> v(1.0, -2.5, 0.0);
  const moreau::error e = caught([&] { moreau::require(false, where, "position must be inside the tube", v); });
  CHECK(e.value() == "(1, -2.5, 0)");
}
