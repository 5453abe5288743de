// SPDX-License-Identifier: MIT
// Convergence criteria of the non-smooth solvers, as policies (MODEL.md §4.4, §4.4a).
// LMGC90 'Quad ' / 'Maxm ' / 'QM/16' on the DV / DVR / DVoR norms, and the Siconos
// natural-map error. `error(m)` is the scalar the criterion compares with the tolerance.
#pragma once

#include <algorithm>
#include <cmath>

#include <moreau/solvers/concepts.hpp>

namespace moreau::solvers::criteria {

/// 'Quad ': |MeanDVoR| < tol, QuadDV < tol, QuadDVR < tol ("faulty contacts are redeemed").
struct quad {
  static double error(const convergence_measures& m) noexcept {
    return std::max({std::abs(m.mean_dv_or), m.quad_dv, m.quad_dvr});
  }
  static bool converged(const convergence_measures& m, double tol) noexcept { return error(m) < tol; }
};

/// 'Maxm ': |MeanDVoR| < tol, MaxmDV < tol, MaxmDVR < tol (the severe norm).
struct maxm {
  static double error(const convergence_measures& m) noexcept {
    return std::max({std::abs(m.mean_dv_or), m.maxm_dv, m.maxm_dvr});
  }
  static bool converged(const convergence_measures& m, double tol) noexcept { return error(m) < tol; }
};

/// 'QM/16': the Quad conditions plus MaxmDV, MaxmDVR < 16.666 tol.
struct qm16 {
  static constexpr double max_factor = 16.666;
  static double error(const convergence_measures& m) noexcept {
    return std::max({quad::error(m), m.maxm_dv / max_factor, m.maxm_dvr / max_factor});
  }
  static bool converged(const convergence_measures& m, double tol) noexcept { return error(m) < tol; }
};

/// Natural-map error of Siconos 4.4 fc3d_compute_error below tol.
struct natural_map {
  static double error(const convergence_measures& m) noexcept { return m.natural_map_error; }
  static bool converged(const convergence_measures& m, double tol) noexcept { return error(m) < tol; }
};

}  // namespace moreau::solvers::criteria
