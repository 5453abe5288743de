// SPDX-License-Identifier: MIT
// Totals of a run: what it cost (wall time per phase) beside how accurate it was (worst
// solver error, unconverged steps, worst interpenetration), printed as a short table or CSV.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

#include <moreau/report/step_report.hpp>

namespace moreau {

/// Totals over a run: the sum of the step reports' costs and the worst accuracy seen.
struct run_totals {
  double energy_start = 0;  ///< kinetic + gravity potential energy before the first step [J]
  double energy_end = 0;    ///< the same after the last step; the drop is what contacts and drag dissipated [J]
  double max_natural_map_error = 0;
  std::uint64_t contact_steps = 0;  ///< Σ contacts over steps
  std::uint64_t steps = 0;
  std::uint64_t iterations = 0;
  std::uint64_t unconverged_steps = 0;
  double max_solver_error = 0;
  double max_interpenetration = 0;
  double detection_seconds = 0, free_velocity_seconds = 0, solve_seconds = 0, update_seconds = 0,
         observer_seconds = 0, check_seconds = 0;

  void add(const step_report& r) {
    ++steps;
    iterations += std::uint64_t(r.solver.iterations);
    if (!r.solver.converged) ++unconverged_steps;
    max_solver_error = std::max(max_solver_error, r.solver.error);
    max_natural_map_error = std::max(max_natural_map_error, r.solver.measures.natural_map_error);
    contact_steps += r.contacts;
    max_interpenetration = std::max(max_interpenetration, r.max_interpenetration);
    detection_seconds += r.detection_seconds;
    free_velocity_seconds += r.free_velocity_seconds;
    solve_seconds += r.solve_seconds;
    update_seconds += r.update_seconds;
    observer_seconds += r.observer_seconds;
    check_seconds += r.solver.check_seconds;
  }
};

/// Prints the totals as a short two-column table.
inline void print_table(std::ostream& os, const run_totals& t) {
  const double total = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds +
                       t.observer_seconds;
  const auto line = [&](const char* name, const std::string& value) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-28s %s\n", name, value.c_str());
    os << buf;
  };
  const auto num = [](double x, const char* fmt = "%.4g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, x);
    return std::string(buf);
  };
  const auto phase = [&](double s) { return num(s, "%.3f s") + " (" + num(total > 0 ? 100 * s / total : 0, "%.1f") + " %)"; };
  os << "run report\n";
  line("steps", std::to_string(t.steps));
  line("mean contacts per step", num(t.steps ? double(t.contact_steps) / double(t.steps) : 0.0));
  line("solver sweeps (total)", std::to_string(t.iterations));
  line("unconverged steps", std::to_string(t.unconverged_steps));
  line("worst solver error", num(t.max_solver_error));
  line("worst natural-map error", num(t.max_natural_map_error));
  line("worst interpenetration / r", num(t.max_interpenetration));
  line("energy start -> end", num(t.energy_start) + " J -> " + num(t.energy_end) + " J (dissipated " +
                                  num(t.energy_start - t.energy_end) + " J)");
  line("time: detection", phase(t.detection_seconds));
  line("time: free velocity+assembly", phase(t.free_velocity_seconds));
  line("time: solve", phase(t.solve_seconds) + ", checks " + num(t.check_seconds, "%.3f s"));
  line("time: update", phase(t.update_seconds));
  line("time: observers/output", phase(t.observer_seconds));
  line("time: total", num(total, "%.3f s"));
}

/// The totals as one JSON object, for scripts.
inline void print_json(std::ostream& os, const run_totals& t) {
  os << "{\"steps\": " << t.steps << ", \"contact_steps\": " << t.contact_steps << ", \"iterations\": " << t.iterations
     << ", \"unconverged_steps\": " << t.unconverged_steps << ", \"max_solver_error\": " << t.max_solver_error
     << ", \"max_natural_map_error\": " << t.max_natural_map_error
     << ", \"max_interpenetration\": " << t.max_interpenetration << ", \"energy_start_J\": " << t.energy_start
     << ", \"energy_end_J\": " << t.energy_end << ", \"seconds\": {\"detection\": " << t.detection_seconds
     << ", \"free_velocity\": " << t.free_velocity_seconds << ", \"solve\": " << t.solve_seconds
     << ", \"checks\": " << t.check_seconds << ", \"update\": " << t.update_seconds
     << ", \"observers\": " << t.observer_seconds << "}}\n";
}

/// One CSV header + row, for scripts.
inline void print_csv(std::ostream& os, const run_totals& t, bool header = true) {
  if (header)
    os << "steps,contact_steps,iterations,unconverged_steps,max_solver_error,max_natural_map_error,"
          "max_interpenetration,energy_start_J,energy_end_J,detection_s,free_velocity_s,solve_s,check_s,update_s,"
          "observer_s\n";
  os << t.steps << ',' << t.contact_steps << ',' << t.iterations << ',' << t.unconverged_steps << ','
     << t.max_solver_error << ',' << t.max_natural_map_error << ',' << t.max_interpenetration << ','
     << t.energy_start << ',' << t.energy_end << ',' << t.detection_seconds << ',' << t.free_velocity_seconds << ',' << t.solve_seconds << ',' << t.check_seconds
     << ',' << t.update_seconds << ',' << t.observer_seconds << '\n';
}

}  // namespace moreau
