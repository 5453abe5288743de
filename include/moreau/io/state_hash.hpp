// SPDX-License-Identifier: MIT
// A 64-bit fingerprint of a world's state (FNV-1a over the bytes of every body's position,
// velocity, orientation and angular velocity, then every contact's impulse in the world frame):
// two runs agree bit for bit when their hashes agree. For golden-value regression tests
// (tests/golden/) and for comparing runs across processes or builds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

#include <moreau/core/math.hpp>

namespace moreau::io {

/// FNV-1a, 64 bit, fed byte by byte.
class fnv1a {
 public:
  void add_bytes(const void* data, std::size_t size) noexcept {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= p[i];
      hash_ *= 0x100000001B3ull;
    }
  }
  /// The bytes of a trivially copyable value (doubles as their IEEE bits, −0 ≠ +0).
  template <class T> void add(const T& value) noexcept {
    static_assert(std::is_trivially_copyable_v<T>);
    add_bytes(&value, sizeof(T));
  }
  template <class Vector> void add_coefficients(const Vector& v) noexcept {
    for (Eigen::Index i = 0; i < v.size(); ++i) add(v.coeff(i));
  }
  [[nodiscard]] std::uint64_t value() const noexcept { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

/// Hash of the bodies' state and of the last step's contact impulses.
template <class World> [[nodiscard]] std::uint64_t state_hash(const World& w) {
  fnv1a h;
  const auto& b = w.bodies();
  h.add(std::uint64_t(w.body_count()));
  for (std::size_t i = 0; i < w.body_count(); ++i) {
    h.add_coefficients(b.position[i]);
    h.add_coefficients(b.velocity[i]);
    if constexpr (requires { b.orientation[i].coeffs(); }) h.add_coefficients(b.orientation[i].coeffs());
    if constexpr (requires { b.angular_velocity[i].x(); }) h.add_coefficients(b.angular_velocity[i]);
  }
  const auto contacts = w.contacts();
  h.add(std::uint64_t(contacts.size()));
  for (const auto& c : contacts) h.add_coefficients(World::world_impulse(c));
  return h.value();
}

}  // namespace moreau::io
