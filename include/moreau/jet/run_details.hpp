// SPDX-License-Identifier: MIT
// What an AWJ program prints beside the result line: every number of one run (sample, phases,
// flight, window, ring pressures and fit, predictors, window sensitivity, cost and the flight's
// run report), and the impact diagnostics of a point averaged over its seeds.
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ostream>
#include <span>
#include <string>

#include <moreau/jet/analysis.hpp>
#include <moreau/jet/impact_diagnostics.hpp>
#include <moreau/jet/jet_run.hpp>
#include <moreau/report/run_report.hpp>

namespace moreau::jet {

namespace detail {
[[gnu::format(printf, 2, 3)]] inline void print_to(std::ostream& os, const char* format, ...) {
  char line[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  os << line;
}
}  // namespace detail

/// Every number of one run and of its analysis, a few lines each, then the flight's run report.
inline void write_run_details(std::ostream& os, const jet_run& run, const jet_result& r) {
  using detail::print_to;
  const auto& s = run.sample;
  print_to(os,
           "sample: %zu beads (%zu dropped by the deposit); deposit phi %.3f; settled %s in %d steps; "
           "H_s = %.3f mm, V = %.4g mm3, phi = %.3f\n",
           s.beads, s.dropped, s.deposit_packing_fraction, s.settled ? "yes" : "no (step cap)", s.settle_steps,
           s.height * 1e3, s.volume * 1e9, s.packing_fraction);
  print_to(os,
           "phases: %zu abrasive beads, Cv achieved %.3f %%, water-bead density %.1f kg/m3 (eq. M), mixture %.1f "
           "kg/m3; KS distance %.3f (5 %% critical %.3f): granulometry %s\n",
           s.phases.abrasive_count, 100 * s.phases.achieved_volume_ratio, s.phases.water_bead_density,
           s.phases.mixture_density, s.phases.ks_distance, s.phases.ks_critical,
           s.phases.granulometry_matches() ? "matches" : "DIFFERS");
  print_to(os, "flight: v0 %.2f m/s, dt %.3g s, mean drag length %.3f m, %zu beads removed by the sinks\n",
           run.exit_velocity, run.time_step, s.mean_drag_length, run.beads_removed);
  print_to(os, "flight steps: %llu in all, %llu in this process, resumed from step %llu\n",
           static_cast<unsigned long long>(run.flight.steps), static_cast<unsigned long long>(run.steps_in_process),
           static_cast<unsigned long long>(run.resumed_from_step));
  print_to(os, "footprint: window [%.3f, %.3f] us (plateau level %.2f N), F = %.3f N (%.3f N inside %.1f mm)\n",
           r.profile.window_begin * 1e6, r.profile.window_end * 1e6, r.window.level, r.profile.mean_force,
           r.profile.mean_force_in_rings, run.parameters.rings.max_radius * 1e3);
  os << "  ring   r_in mm   P_mean MPa   Gauss MPa\n";
  for (std::size_t i = 0; i < r.profile.mean_pressure.size(); ++i)
    print_to(os, "  %4zu   %7.2f   %10.3f   %9.3f%s\n", i, r.profile.inner_radius[i] * 1e3,
             r.profile.mean_pressure[i] * 1e-6, r.fit.model_pressure[i] * 1e-6, i == 0 ? "   (excluded)" : "");
  print_to(os, "fit (F forced): rG = %.4f mm, Pmax = F/(pi rG^2) = %.2f MPa, correlation %.2f %% (Pearson), R2 %.4f\n",
           r.fit.gaussian_radius * 1e3, r.fit.peak_pressure * 1e-6, r.fit.correlation_percent, r.fit.r_squared);
  print_to(os,
           "predictors: eq. 5 F = %.3f N; mass conservation F = %.3f N; momentum balance F/(rho S v0 v(h)) = %.3f\n",
           r.force_eq5, r.force_mass_conservation, r.momentum_balance);
  print_to(os, "window sensitivity (+-30 %% duration): rG %.1f %%, Pmax %.1f %%\n",
           100 * r.gaussian_radius_sensitivity.max_relative_deviation,
           100 * r.peak_pressure_sensitivity.max_relative_deviation);
  print_to(os, "cost: deposit %.2f s, settling %.2f s, flight %.2f s\n", run.deposit_seconds, run.settle_seconds,
           run.flight_seconds);
  print_table(os, run.flight);
}

/// The impact diagnostics of a point, means over its seeds, one line (no trailing newline).
[[nodiscard]] inline std::string impact_line(std::span<const impact_summary> seeds) {
  const auto mean = [&](auto field) {
    double sum = 0;
    for (const auto& s : seeds) sum += field(s);
    return seeds.empty() ? std::nan("") : sum / double(seeds.size());
  };
  const auto last_radius = [](const impact_summary& s) {
    double last = std::nan("");
    for (const double x : s.flight_radius)
      if (!std::isnan(x)) last = x;
    return last;
  };
  char line[512];
  std::snprintf(line, sizeof line,
                "impact: stagnant zone %.1f beads, height %.3f mm, width %.3f mm; deceleration length on the axis "
                "%.3f mm; jet radius in flight %.3f mm (first bin) -> %.3f mm (last bin)",
                mean([](const auto& s) { return double(s.stagnant_count); }),
                1e3 * mean([](const auto& s) { return s.stagnant_height; }),
                1e3 * mean([](const auto& s) { return s.stagnant_width; }),
                1e3 * mean([](const auto& s) { return s.deceleration_length; }),
                1e3 * mean([](const auto& s) { return s.flight_radius.front(); }), 1e3 * mean(last_radius));
  return line;
}

}  // namespace moreau::jet
