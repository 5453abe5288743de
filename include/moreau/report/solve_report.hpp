// SPDX-License-Identifier: MIT
// What a contact solver reports about one step: effort (sweeps, checks, time in checks)
// beside accuracy (both families of convergence measures). Plain data, no physics.
#pragma once

#include <cstddef>

namespace moreau {

/// LMGC90's convergence quantities (MODEL.md §4.4) without the division by tol, plus the
/// Siconos natural-map error (MODEL.md §4.4a). All are evaluated at one iterate.
struct convergence_measures {
  double mean_dv_or = 0;         ///< ΣDVoR/ΣWRR (the "energetic" test)
  double quad_dv = 0;            ///< sqrt(ΣDVDV/N)/QuadWR
  double maxm_dv = 0;            ///< sqrt(max DVDV)/QuadWR
  double quad_dvr = 0;           ///< sqrt(ΣDVDVRR/N)/MeanWRR
  double maxm_dvr = 0;           ///< sqrt(max DVDVRR)/MeanWRR
  double natural_map_error = 0;  ///< ‖r − Π_K(r − (u + μ‖u_T‖e_N))‖/max(‖q‖, ‖r‖, ‖u‖)
  std::size_t loaded_contacts = 0;  ///< N: contacts with a non-zero reaction
};

/// The solver family that produced the reported iterate (solvers/automatic.hpp may hand over).
enum class solver_family : unsigned char {
  gauss_seidel,  ///< NLGS, matrix-free or on a stored W
  admm,          ///< ADMM on the De Saxcé form (solvers/admm.hpp)
  newton,        ///< semi-smooth Newton on the Alart–Curnier function (solvers/semismooth_newton.hpp)
};

[[nodiscard]] constexpr const char* to_text(solver_family f) noexcept {
  return f == solver_family::admm ? "admm" : f == solver_family::newton ? "newton" : "nlgs";
}

struct solve_report {
  int iterations = 0;        ///< sweeps, plus ADMM and Newton iterations when they ran
  int checks = 0;            ///< convergence checks done
  bool converged = true;     ///< the criterion held at the last check
  double error = 0;          ///< the criterion's own error measure at the last check (≤ tolerance when converged)
  convergence_measures measures{};  ///< both families at the last check
  double check_seconds = 0;  ///< wall time spent in convergence checks [s]
  solver_family finished_by = solver_family::gauss_seidel;  ///< who produced the last iterate
  int admm_iterations = 0;   ///< the ADMM part of `iterations`
  int newton_iterations = 0; ///< the semi-smooth Newton part of `iterations`
  int threads = 1;           ///< the largest thread team that swept (1: every sweep on one thread)
};

}  // namespace moreau
