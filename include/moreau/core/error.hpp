// SPDX-License-Identifier: MIT
// moreau::error: the one exception type of the library, for bad user input. It carries what
// was wrong, the offending value as text and where it was found, so a message always names
// the value ("moreau::world::add_body: radius must be finite and > 0 (got -0.001)").
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace moreau {

class error : public std::runtime_error {
 public:
  error(std::string_view where, std::string_view what_is_wrong, std::string_view value)
      : std::runtime_error(compose(where, what_is_wrong, value)),
        where_(where),
        what_is_wrong_(what_is_wrong),
        value_(value) {}

  /// The API entry point that refused the input, e.g. "moreau::world::add_body".
  [[nodiscard]] const std::string& where() const noexcept { return where_; }
  /// The rule that was broken, e.g. "radius must be finite and > 0".
  [[nodiscard]] const std::string& what_is_wrong() const noexcept { return what_is_wrong_; }
  /// The offending value, printed with full precision.
  [[nodiscard]] const std::string& value() const noexcept { return value_; }

 private:
  static std::string compose(std::string_view where, std::string_view what_is_wrong, std::string_view value) {
    std::string s;
    s.append(where).append(": ").append(what_is_wrong);
    if (!value.empty()) s.append(" (got ").append(value).append(")");
    return s;
  }
  std::string where_;
  std::string what_is_wrong_;
  std::string value_;
};

namespace detail {

/// Shortest text that reads back to the same value (std::to_chars), e.g. 0.4, not 0.40000000000000002.
template <class V>
[[nodiscard]] std::string to_text(const V& value) {
  if constexpr (std::is_floating_point_v<V>) {
    std::array<char, 64> buffer{};
    const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
    return std::string(buffer.data(), end);
  } else if constexpr (requires { value.x(); value.y(); value.z(); }) {
    return '(' + to_text(value.x()) + ", " + to_text(value.y()) + ", " + to_text(value.z()) + ')';
  } else {
    std::ostringstream os;
    os << value;
    return os.str();
  }
}

}  // namespace detail

/// Throws moreau::error unless `condition`; the value is formatted only on failure.
template <class V>
inline void require(bool condition, std::string_view where, std::string_view what_is_wrong, const V& value) {
  if (!condition) [[unlikely]]
    throw error(where, what_is_wrong, detail::to_text(value));
}

/// `value` must be finite and strictly positive; `name` is the parameter's documented name.
template <class T>
inline void require_positive(T value, std::string_view where, std::string_view name) {
  if (!(std::isfinite(value) && value > T(0))) [[unlikely]]
    throw error(where, std::string(name) + " must be finite and > 0", detail::to_text(value));
}

/// `value` must lie in the closed interval [lo, hi] (NaN fails).
template <class T>
inline void require_in_range(T value, T lo, T hi, std::string_view where, std::string_view name) {
  if (!(value >= lo && value <= hi)) [[unlikely]]
    throw error(where, std::string(name) + " must lie in [" + detail::to_text(lo) + ", " + detail::to_text(hi) + "]",
                detail::to_text(value));
}

}  // namespace moreau
