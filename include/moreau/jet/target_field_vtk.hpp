// SPDX-License-Identifier: MIT
// The target pressure field of a jet run as VTK files for ParaView, beside the particle files
// of io::vtk_writer: file k holds the ring pressures averaged over the steps since file k − 1
// (the writer's file k is written after step k·n, so the two series line up frame by frame),
// and one more file the stabilized-window average with the Gaussian fit (MODEL.md §5).
// Written after the run from the sensor's per-step ring impulses; nothing is added per step.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include <moreau/core/error.hpp>
#include <moreau/io/vtk_rings.hpp>
#include <moreau/jet/abrasive_jet.hpp>

namespace moreau::jet {

/// Writes <prefix>_target_NNNNNN.vtk every `every_n_steps` steps of the flight and
/// <prefix>_target_window.vtk. Returns the number of files written.
inline std::uint64_t write_target_field_vtk(const std::string& prefix, std::uint64_t every_n_steps,
                                            const jet_run& run, const jet_result& result) {
  constexpr const char* where = "moreau::jet::write_target_field_vtk";
  require(every_n_steps >= 1, where, "every_n_steps must be >= 1", every_n_steps);
  require(run.sensor.has_value(), where, "the run has no target sensor; steps", run.flight.steps);
  const target_sensor& sensor = *run.sensor;
  const io::ring_field_vtk_parameters at_target{.centre = {0, 0, -run.parameters.standoff}};
  const auto& t = sensor.times();
  std::uint64_t files = 0;
  char suffix[40];
  // Step s runs from t[s] − Δt to t[s]; window bounds half a step off the step boundaries
  // take whole steps whatever the round-off of t.
  const double half = run.time_step / 2;
  for (std::size_t step = 0; step < sensor.step_count(); step += every_n_steps, ++files) {
    const double begin = step == 0 ? t[0] - 3 * half : t[step - every_n_steps] - half;
    std::snprintf(suffix, sizeof suffix, "_target_%06llu.vtk", static_cast<unsigned long long>(files));
    io::write_ring_field_vtk(prefix + suffix, sensor.profile(begin, t[step] - half), {}, at_target);
  }
  io::write_ring_field_vtk(prefix + "_target_window.vtk", result.profile, result.fit.model_pressure, at_target);
  return files + 1;
}

}  // namespace moreau::jet
