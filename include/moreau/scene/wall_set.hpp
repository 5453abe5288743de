// SPDX-License-Identifier: MIT
// The fixed walls of a world (planes and inner tube walls) with their materials and on/off
// flags, and the key a contact uses for its wall partner: wall_bit | cylinder_bit? | index.
// Used for every shape set; the narrow phase reads the arrays directly.
#pragma once

#include <cstdint>
#include <vector>

#include <moreau/boundaries/cylinder.hpp>
#include <moreau/boundaries/plane.hpp>
#include <moreau/core/error.hpp>

namespace moreau {

/// Handle of a wall: which kind and its index among walls of that kind.
struct wall_handle {
  enum class kind : std::uint8_t { plane, cylinder };
  kind type;
  std::uint32_t index;
  friend bool operator==(const wall_handle&, const wall_handle&) = default;
};

template <std::floating_point T> struct wall_set {
  using plane_type = boundaries::plane<T>;
  using cylinder_type = boundaries::cylinder<T>;
  /// A contact's partner with this bit set is a wall, not a body slot.
  static constexpr std::uint32_t wall_bit = 0x80000000u;
  /// ... and with this one too, a cylinder.
  static constexpr std::uint32_t cylinder_bit = 0x40000000u;

  std::vector<plane_type> planes;            ///< unit normals
  std::vector<std::uint32_t> plane_material;
  std::vector<bool> plane_enabled;
  std::vector<cylinder_type> cylinders;      ///< unit axes
  std::vector<std::uint32_t> cylinder_material;
  std::vector<bool> cylinder_enabled;

  /// Adds a (validated) plane, normalised.
  wall_handle add(const plane_type& wall, std::uint32_t material) {
    planes.push_back(wall.normalized());
    plane_material.push_back(material);
    plane_enabled.push_back(true);
    return {wall_handle::kind::plane, static_cast<std::uint32_t>(planes.size() - 1)};
  }
  /// Adds a (validated, normalised) tube.
  wall_handle add(const cylinder_type& wall, std::uint32_t material) {
    cylinders.push_back(wall);
    cylinder_material.push_back(material);
    cylinder_enabled.push_back(true);
    return {wall_handle::kind::cylinder, static_cast<std::uint32_t>(cylinders.size() - 1)};
  }
  void set_enabled(wall_handle w, bool enabled) {
    auto& flags = w.type == wall_handle::kind::plane ? plane_enabled : cylinder_enabled;
    require(w.index < flags.size(), "moreau::world::set_wall_enabled", "no such wall", w.index);
    flags[w.index] = enabled;
  }
  /// The partner key of contacts with wall w.
  [[nodiscard]] std::uint32_t key(wall_handle w) const noexcept {
    return wall_bit | (w.type == wall_handle::kind::cylinder ? cylinder_bit : 0u) | w.index;
  }
  /// The material of the wall a partner key names.
  [[nodiscard]] std::uint32_t material_of(std::uint32_t partner) const noexcept {
    const std::uint32_t index = partner & ~(wall_bit | cylinder_bit);
    return (partner & cylinder_bit) ? cylinder_material[index] : plane_material[index];
  }
};

}  // namespace moreau
