// SPDX-License-Identifier: MIT
// The two accuracy measures of an iterate of an assembled local problem (contact/local_problem.hpp):
// the Siconos natural-map error (MODEL.md §4.4a) and the LMGC90 DV / DVR / DVoR norms with a
// general 3×3 W_αα (MODEL.md §4.4).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/contact/local_problem.hpp>
#include <moreau/core/math.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/solvers/lmgc90_norms.hpp>
#include <moreau/solvers/local_solve.hpp>

namespace moreau::solvers {

using contact::block_sparse_matrix;
using contact::local_problem;

/// A stored-problem solver's extra stopping test on its iterate r, besides its natural-map
/// tolerance: the default accepts nothing more (automatic.hpp passes the world's criterion).
struct natural_map_only {
  constexpr bool operator()(const Eigen::VectorXd&) const noexcept { return false; }
};

/// u = W r + q.
[[nodiscard]] inline Eigen::VectorXd local_velocity(const local_problem& p, const Eigen::VectorXd& reaction) {
  Eigen::VectorXd u = p.delassus * reaction;
  u += p.free_velocity;
  return u;
}

/// Siconos 4.4 fc3d_compute_error at r: with u = W r + q and, per contact,
/// F_α = r_α − Π_Kμ(r_α − (u_α + μ_α‖u_T,α‖e_N)),
///   error = sqrt(Σ_α ‖F_α‖²) / max(‖q‖, ‖r‖, ‖u‖)    (undivided when that max < DBL_EPSILON).
/// Zero exactly at a solution; dimensionless when W is well scaled. O(nnz(W)).
[[nodiscard]] inline double natural_map_error(const local_problem& p, const Eigen::VectorXd& reaction) {
  const Eigen::VectorXd u = local_velocity(p, reaction);
  double sum_f = 0;
  for (std::size_t a = 0; a < p.contact_count(); ++a) {
    const Eigen::Index i = Eigen::Index(3 * a);
    sum_f += detail::natural_map_residual(reaction.segment<3>(i), u.segment<3>(i), p.friction[Eigen::Index(a)])
                 .squaredNorm();
  }
  const double scale = std::max({p.free_velocity.norm(), reaction.norm(), u.norm()});
  return scale < std::numeric_limits<double>::epsilon() ? std::sqrt(sum_f) : std::sqrt(sum_f) / scale;
}

/// LMGC90's convergence measures (MODEL.md §4.4) at the iterate `current` (r⁰), given
/// `solved` (r¹): for every α the local solution with the other contacts frozen at r⁰, not
/// applied (a "check" sweep). With W = W_αα a general 3×3 block, per contact
///   r̄ = ½(r⁰ + r¹), Δv = W(r⁰ − r¹), DVDV = |Δv|², DVDVRR = |Δv|²|r̄|², DVoR = r̄·Δv,
///   WRR = ½(W r⁰·r⁰ + W r¹·r¹), WRWR = ½(|W r⁰|² + |W r¹|²),
/// summed (or maxed) over contacts and normalised as in nonlinear_gauss_seidel::measure();
/// N counts contacts with r¹_n > 0. natural_map_error is filled at r⁰. O(nnz(W)).
[[nodiscard]] inline convergence_measures lmgc90_measures(const local_problem& p, const Eigen::VectorXd& current,
                                                          const Eigen::VectorXd& solved) {
  lmgc90_norm_sums sums;
  for (std::size_t a = 0; a < p.contact_count(); ++a) {
    const Eigen::Index i = Eigen::Index(3 * a);
    const Eigen::Matrix3d& w = p.delassus.diagonal_block(a);
    const Eigen::Vector3d r0 = current.segment<3>(i);
    const Eigen::Vector3d r1 = solved.segment<3>(i);
    sums.add(r0, r1, Eigen::Vector3d(w * r0), Eigen::Vector3d(w * r1));
  }
  convergence_measures m;
  sums.finish(m);
  m.natural_map_error = natural_map_error(p, current);
  return m;
}

}  // namespace moreau::solvers
