// SPDX-License-Identifier: MIT
// Phase assignment of the settled sample (MODEL.md §2.3, step 4): beads are drawn at random
// (seeded) as abrasive until their volume is the closest to Cv·V, V = π R_c² H_s the sample
// volume; the abrasive diameters are checked against the parent granulometry with a two-sample
// Kolmogorov–Smirnov test; the water beads get the corrected density of eq. M,
//   ρ_wb = ρ_w (V − V_ab)/V_wb,
// so the mean sample density is exactly Cv ρ_ab + (1 − Cv) ρ_w (the mixture density of eq. 5).
#pragma once

#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/particles/generation/size_distributions.hpp>

namespace moreau::jet {

struct phase_parameters {
  double abrasive_volume_ratio = 0.0;  ///< Cv = V_ab/V ∈ [0, 1) [-]
  double abrasive_density = 4100.0;    ///< ρ_ab, garnet [kg/m³]
  double water_density = 1000.0;       ///< ρ_w [kg/m³]
  double ks_alpha = 0.05;              ///< level of the granulometry check [-]
  std::uint64_t seed = 1;              ///< draws the abrasive beads [-]
};

struct phase_assignment {
  std::vector<bool> is_abrasive;       ///< per bead
  std::size_t abrasive_count = 0;      ///< [-]
  double abrasive_volume = 0;          ///< V_ab [m³]
  double water_bead_volume = 0;        ///< V_wb [m³]
  double achieved_volume_ratio = 0;    ///< V_ab/V [-]
  double water_bead_density = 0;       ///< ρ_wb of eq. M [kg/m³]
  double mixture_density = 0;          ///< Cv ρ_ab + (1 − Cv) ρ_w with the achieved Cv [kg/m³]
  double ks_distance = 0;              ///< abrasive vs all diameters [-]
  double ks_critical = 0;              ///< critical value at ks_alpha (0 when no abrasive) [-]
  [[nodiscard]] bool granulometry_matches() const noexcept { return abrasive_count == 0 || ks_distance <= ks_critical; }
};

/// radii [m] of the settled beads, sample_volume V [m³].
[[nodiscard]] inline phase_assignment assign_phases(std::span<const double> radii, double sample_volume,
                                                    const phase_parameters& p) {
  constexpr const char* where = "moreau::jet::assign_phases";
  require(!radii.empty(), where, "the sample must hold beads; count", radii.size());
  require_positive(sample_volume, where, "sample_volume");
  require(p.abrasive_volume_ratio >= 0.0 && p.abrasive_volume_ratio < 1.0, where,
          "abrasive_volume_ratio must lie in [0, 1)", p.abrasive_volume_ratio);
  require_positive(p.abrasive_density, where, "abrasive_density");
  require_positive(p.water_density, where, "water_density");
  double bead_volume = 0;
  for (const double r : radii) bead_volume += 4.0 / 3.0 * math::pi<double> * r * r * r;
  require(bead_volume <= sample_volume * (1 + 1e-9), where,
          "bead volume exceeds the sample volume (packing fraction > 1); bead volume", bead_volume);

  phase_assignment out;
  out.is_abrasive.assign(radii.size(), false);
  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  split_mix64 rng(p.seed);
  moreau::shuffle(order.begin(), order.size(), rng);
  const double target = p.abrasive_volume_ratio * sample_volume;
  for (const std::size_t i : order) {
    const double v = 4.0 / 3.0 * math::pi<double> * radii[i] * radii[i] * radii[i];
    // Stop at the draw that brings V_ab closest to the target.
    if (std::abs(out.abrasive_volume + v - target) >= std::abs(out.abrasive_volume - target)) break;
    out.is_abrasive[i] = true;
    out.abrasive_volume += v;
    ++out.abrasive_count;
  }
  out.water_bead_volume = bead_volume - out.abrasive_volume;
  require(out.water_bead_volume > 0, where, "no water beads left: abrasive_volume_ratio too high", p.abrasive_volume_ratio);
  out.achieved_volume_ratio = out.abrasive_volume / sample_volume;
  out.water_bead_density = p.water_density * (sample_volume - out.abrasive_volume) / out.water_bead_volume;
  out.mixture_density = out.achieved_volume_ratio * p.abrasive_density + (1 - out.achieved_volume_ratio) * p.water_density;
  if (out.abrasive_count > 0) {
    std::vector<double> all(radii.begin(), radii.end()), abrasive;
    for (std::size_t i = 0; i < radii.size(); ++i)
      if (out.is_abrasive[i]) abrasive.push_back(radii[i]);
    out.ks_distance = generation::ks_distance(abrasive, all);
    out.ks_critical = generation::ks_critical_value(abrasive.size(), all.size(), p.ks_alpha);
  }
  return out;
}

}  // namespace moreau::jet
