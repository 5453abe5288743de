// SPDX-License-Identifier: MIT
// The footprint of an ensemble of independent runs (MODEL.md §7: "ensembles of independent
// samples"): the ring pressures are averaged over the runs first and that one profile is fitted
// (eq. 4, F forced to the mean force), so Pmax = F̄/(π rG²) holds for the ensemble as for a run,
// and a few noisy runs cannot pull the mean of per-run fits. Standard errors by the jackknife
// over runs (leave one run out, refit): a run is the independent unit, the rings of one run are
// not independent of each other.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/post/gaussian_fit.hpp>
#include <moreau/post/ring_pressure.hpp>

namespace moreau::post {

struct pooled_footprint {
  ring_pressure_profile profile{};        ///< P̄_i and F̄ averaged over the runs
  gaussian_fit_result fit{};              ///< the fit of that profile
  std::size_t runs = 0;                   ///< [-]
  double force_standard_error = 0;        ///< jackknife SE of F̄ (= sample SD/√n) [N]
  double gaussian_radius_standard_error = 0;  ///< jackknife SE of rG [m]
  double peak_pressure_standard_error = 0;    ///< jackknife SE of Pmax [Pa]
  double correlation_standard_error = 0;      ///< jackknife SE of the correlation [%]
};

/// Mean of ring profiles on one ring grid, each run weighing the same; `skip` leaves one out
/// (npos: none).
[[nodiscard]] inline ring_pressure_profile mean_profile(std::span<const ring_pressure_profile> profiles,
                                                        std::size_t skip = std::size_t(-1)) {
  constexpr const char* where = "moreau::post::mean_profile";
  require(profiles.size() > (skip < profiles.size() ? 1u : 0u), where, "needs at least one profile; count",
          profiles.size());
  const std::size_t rings = profiles.front().mean_pressure.size();
  ring_pressure_profile mean = profiles.front();
  mean.mean_pressure.assign(rings, 0.0);
  mean.contact_count.assign(rings, 0);
  mean.mean_force = mean.mean_force_in_rings = 0;
  double n = 0;
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    if (k == skip) continue;
    const auto& p = profiles[k];
    require(p.mean_pressure.size() == rings, where, "every profile needs the same ring count; found",
            p.mean_pressure.size());
    for (std::size_t i = 0; i < rings; ++i) {
      require(p.inner_radius[i] == mean.inner_radius[i] && p.outer_radius[i] == mean.outer_radius[i], where,
              "every profile needs the same rings; inner radius", p.inner_radius[i]);
      mean.mean_pressure[i] += p.mean_pressure[i];
      mean.contact_count[i] += p.contact_count[i];
    }
    mean.mean_force += p.mean_force;
    mean.mean_force_in_rings += p.mean_force_in_rings;
    n += 1;
  }
  for (double& x : mean.mean_pressure) x /= n;
  mean.mean_force /= n;
  mean.mean_force_in_rings /= n;
  return mean;
}

[[nodiscard]] inline pooled_footprint pool_profiles(std::span<const ring_pressure_profile> profiles,
                                                    const gaussian_fit_parameters& fit = {}) {
  require(!profiles.empty(), "moreau::post::pool_profiles", "needs at least one profile; count", profiles.size());
  pooled_footprint out;
  out.runs = profiles.size();
  out.profile = mean_profile(profiles);
  out.fit = fit_gaussian(out.profile, fit);
  const std::size_t n = profiles.size();
  if (n < 2) return out;
  std::vector<double> force(n), radius(n), peak(n), correlation(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ring_pressure_profile p = mean_profile(profiles, k);
    const gaussian_fit_result f = fit_gaussian(p, fit);
    force[k] = p.mean_force;
    radius[k] = f.gaussian_radius;
    peak[k] = f.peak_pressure;
    correlation[k] = f.correlation_percent;
  }
  const auto jackknife = [n](const std::vector<double>& x) {
    double mean = 0;
    for (const double v : x) mean += v / double(n);
    double ss = 0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    return std::sqrt(double(n - 1) / double(n) * ss);
  };
  out.force_standard_error = jackknife(force);
  out.gaussian_radius_standard_error = jackknife(radius);
  out.peak_pressure_standard_error = jackknife(peak);
  out.correlation_standard_error = jackknife(correlation);
  return out;
}

}  // namespace moreau::post
