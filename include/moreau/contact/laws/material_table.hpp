// SPDX-License-Identifier: MIT
// Materials (density) and the symmetric table of per-pair law parameters (friction,
// restitution). A pair never set uses the law's world-wide defaults.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <moreau/contact/laws/concepts.hpp>
#include <moreau/core/error.hpp>

namespace moreau::io {
struct checkpoint_access;  // io/checkpoint.hpp
}  // namespace moreau::io

namespace moreau::contact {

/// What a body is made of.
struct material {
  double density = 1000.0;  ///< mass density ρ > 0 [kg/m³]
};

template <ContactLaw Law> class material_table {
  friend struct moreau::io::checkpoint_access;

 public:
  using pair_parameters = typename Law::pair_parameters;

  explicit material_table(pair_parameters defaults = {}) : defaults_(defaults) {}

  std::uint32_t add(const material& m) {
    require_positive(m.density, "moreau::world::add_material", "density");
    materials_.push_back(m);
    const std::size_t n = materials_.size();
    std::vector<pair_parameters> grown(n * n, defaults_);
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (std::size_t j = 0; j + 1 < n; ++j) grown[i * n + j] = pairs_[i * (n - 1) + j];
    pairs_.swap(grown);
    return static_cast<std::uint32_t>(n - 1);
  }

  void set_pair(std::uint32_t a, std::uint32_t b, const pair_parameters& p) {
    check_index(a);
    check_index(b);
    Law::validate(p, "moreau::world::set_interaction");
    pairs_[a * size() + b] = p;
    pairs_[b * size() + a] = p;
  }

  [[nodiscard]] const pair_parameters& pair(std::uint32_t a, std::uint32_t b) const noexcept {
    return pairs_[a * size() + b];
  }
  [[nodiscard]] const material& operator[](std::uint32_t i) const noexcept { return materials_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return materials_.size(); }

  void check_index(std::uint32_t i) const {
    require(i < size(), "moreau::world", "material index out of range; create materials with add_material", i);
  }

 private:
  pair_parameters defaults_;
  std::vector<material> materials_;
  std::vector<pair_parameters> pairs_;
};

}  // namespace moreau::contact
