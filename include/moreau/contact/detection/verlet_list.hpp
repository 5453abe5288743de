// SPDX-License-Identifier: MIT
// Broad phase with a Verlet list (Verlet 1967; LAMMPS/LIGGGHTS "neighbor skin"): the pairs
// whose bounding spheres lie within alert + skin are listed from a cell grid, and the list is
// reused while no body has moved far enough to bring an unlisted pair within the alert
// distance. Between two builds a step costs one pass over the bodies and one over the list,
// instead of 27 hashed cell lookups per body and a distance test per grid candidate.
//
// Validity (exact, so the candidates stay a superset of the pairs within alert): with x⁰, r⁰
// the centres and radii at the build, e_i = (x_i − x⁰_i) − d̄ for any common shift d̄ (here
// the mean displacement, so a jet moving as a block never forces a rebuild), a pair's centre
// distance changed by at most |e_i| + |e_j| ≤ 2 max|e|. The list holds every pair with
// |x⁰_i − x⁰_j| < r_i + r_j + alert⁰ + skin, so it still holds every pair now within alert if
//   alert + 2 max_i |e_i| ≤ alert⁰ + skin   and every radius equals its r⁰.
// Otherwise (or when the body count changed) the list is rebuilt. Bodies removed, added or
// renumbered show up as radius changes or large displacements of their slots, so no
// invalidation call is needed; the check is O(N) with no allocation.
//
// The list is kept sorted by (i, j): a caller that filters it by the exact alert test then
// gets the pairs in an order that depends on the configuration only, not on when the list was
// built, so a run restarted from a checkpoint (a fresh list) continues bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <moreau/contact/detection/concepts.hpp>
#include <moreau/contact/detection/uniform_grid.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

template <class Grid = uniform_grid> class verlet_list {
 public:
  struct parameters {
    typename Grid::parameters grid{};  ///< the grid that builds the list
    /// skin = skin_factor × the largest radius, ≥ 0. Larger: a longer list and fewer builds;
    /// 0: a build every step (the grid alone, plus the list's distance filter) [-]
    double skin_factor = 0.5;
  };

  verlet_list() = default;
  explicit verlet_list(parameters p) : params_(p), grid_(p.grid) {}

  template <std::floating_point T>
  void rebuild(std::span<const vec3<T>> centres, std::span<const T> radii, T alert) {
    if (!still_valid(centres, radii, double(alert))) build(centres, radii, double(alert));
  }

  /// fn(i, j) for every listed pair, i < j; each pair once, in ascending (i, j).
  template <class Fn> void for_each_candidate_pair(Fn&& fn) const {
    for (const auto& [i, j] : pairs_) fn(i, j);
  }

  /// The listed pairs, in the order for_each_candidate_pair gives them (a caller can split them).
  [[nodiscard]] std::span<const std::pair<std::uint32_t, std::uint32_t>> pairs() const noexcept { return pairs_; }

  [[nodiscard]] std::uint64_t builds() const noexcept { return builds_; }   ///< list builds so far [-]
  [[nodiscard]] std::uint64_t queries() const noexcept { return queries_; } ///< rebuild() calls so far [-]
  [[nodiscard]] std::size_t size() const noexcept { return pairs_.size(); } ///< listed pairs [-]

 private:
  template <std::floating_point T>
  bool still_valid(std::span<const vec3<T>> centres, std::span<const T> radii, double alert) {
    ++queries_;
    const std::size_t n = centres.size();
    if (builds_ == 0 || n != reference_.size()) return false;
    vec3<double> shift = vec3<double>::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      if (double(radii[i]) != reference_radius_[i]) return false;
      shift += centres[i].template cast<double>() - reference_[i];
    }
    if (n > 0) shift /= double(n);
    // max |e_i| allowed, less a relative 1e-12 so that rounding never lets a pair at the edge in
    const double budget = (built_alert_ + skin_ - alert) / 2 * (1 - 1e-12);
    if (!(budget >= 0)) return false;
    const double budget2 = budget * budget;
    for (std::size_t i = 0; i < n; ++i)
      if (!((centres[i].template cast<double>() - reference_[i] - shift).squaredNorm() <= budget2)) return false;
    return true;
  }

  template <std::floating_point T>
  void build(std::span<const vec3<T>> centres, std::span<const T> radii, double alert) {
    const std::size_t n = centres.size();
    double r_max = 0;
    for (const T r : radii) r_max = std::max(r_max, double(r));
    skin_ = std::max(0.0, params_.skin_factor) * r_max;
    built_alert_ = alert;
    const double reach = alert + skin_;
    grid_.rebuild(centres, radii, T(reach));
    pairs_.clear();
    grid_.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
      const double limit = double(radii[i]) + double(radii[j]) + reach;
      if ((centres[i] - centres[j]).template cast<double>().squaredNorm() < limit * limit) pairs_.emplace_back(i, j);
    });
    std::sort(pairs_.begin(), pairs_.end());
    reference_.resize(n);
    reference_radius_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      reference_[i] = centres[i].template cast<double>();
      reference_radius_[i] = double(radii[i]);
    }
    ++builds_;
  }

  parameters params_{};
  Grid grid_{};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
  std::vector<vec3<double>> reference_;
  std::vector<double> reference_radius_;
  double skin_ = 0, built_alert_ = 0;
  std::uint64_t builds_ = 0, queries_ = 0;
};

static_assert(BroadPhase<verlet_list<>>);

}  // namespace moreau::contact
