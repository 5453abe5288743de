// SPDX-License-Identifier: MIT
// The report of one time step: what it cost (wall time per phase) beside how accurate it
// was (solver error, interpenetration). Filled by the world as it steps.
#pragma once

#include <cstddef>

#include <moreau/report/solve_report.hpp>

namespace moreau {

struct step_report {
  std::size_t bodies = 0;             ///< bodies at the end of the step
  std::size_t contacts = 0;           ///< contacts in the step's problem
  solve_report solver{};              ///< iterations, error, convergence
  double max_interpenetration = 0;    ///< max over contacts of max(0, −g_end)/r_local at step end [-]
  double mean_interpenetration = 0;   ///< mean over contacts of the same ratio [-]
  double detection_seconds = 0;       ///< prediction + broad + narrow phase + warm-start matching [s]
  double free_velocity_seconds = 0;   ///< external forces and assembly of the local problem; explicit integrators: forces and kicks/drifts [s]
  double solve_seconds = 0;           ///< contact solver, checks included [s]
  double update_seconds = 0;          ///< velocity/position/orientation update [s]
  double observer_seconds = 0;        ///< observers called by moreau::integrate [s]
  double critical_time_step = 0;      ///< explicit integrators: stability limit of this step, 0 for NSCD [s]
  bool above_critical_step = false;   ///< explicit integrators: Δt exceeded the critical step (warn mode)

  [[nodiscard]] double total_seconds() const noexcept {
    return detection_seconds + free_velocity_seconds + solve_seconds + update_seconds + observer_seconds;
  }
};

}  // namespace moreau
