// SPDX-License-Identifier: MIT
// Legacy-VTK writer of a ring pressure field (ParaView, VisIt): the target plane as a disc of
// annular cells, ring i split into `sectors` cells, each carrying the ring's mean pressure
// [MPa] and, when given, the fitted Gaussian's ring average [MPa]. Ring 0 is a fan of
// triangles around the axis. The pressures are ring averages (MODEL.md §5), so the field is
// axisymmetric by construction; the sectors only make the disc render as a disc.
#pragma once

#include <cmath>
#include <cstddef>
#include <fstream>
#include <span>
#include <string>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/post/ring_pressure.hpp>

namespace moreau::io {

struct ring_field_vtk_parameters {
  vec3<double> centre{0, 0, 0};  ///< where the jet axis meets the target plane [m]
  int sectors = 48;              ///< cells per ring around the axis, ≥ 3 [-]
};

/// Writes the rings of `profile` (its inner/outer radii and mean pressures) on the plane
/// z = centre.z, normal to the jet axis (the z axis). `model_pressure`, if not empty, has one
/// value per ring [Pa] (e.g. gaussian_fit_result::model_pressure).
inline void write_ring_field_vtk(const std::string& path, const post::ring_pressure_profile& profile,
                                 std::span<const double> model_pressure = {},
                                 const ring_field_vtk_parameters& p = {}) {
  constexpr const char* where = "moreau::io::write_ring_field_vtk";
  require(p.sectors >= 3, where, "sectors must be >= 3", p.sectors);
  const std::size_t rings = profile.mean_pressure.size();
  require(rings > 0, where, "the profile has no ring; rings", rings);
  require(profile.inner_radius.size() == rings && profile.outer_radius.size() == rings, where,
          "the profile's radii and pressures differ in length; pressures", rings);
  require(model_pressure.empty() || model_pressure.size() == rings, where,
          "model_pressure must be empty or have one value per ring; values", model_pressure.size());
  std::ofstream out(path);
  require(bool(out), where, "cannot open the file for writing", path);
  out.precision(9);
  const auto sectors = static_cast<std::size_t>(p.sectors);
  // Points: the centre, then `sectors` points on each ring's outer circle.
  out << "# vtk DataFile Version 3.0\nmoreau ring pressures, window [" << profile.window_begin << ", "
      << profile.window_end << "] s\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << 1 + rings * sectors << " double\n";
  out << p.centre.x() << ' ' << p.centre.y() << ' ' << p.centre.z() << '\n';
  for (std::size_t i = 0; i < rings; ++i)
    for (std::size_t j = 0; j < sectors; ++j) {
      const double angle = 2 * math::pi<double> * double(j) / double(sectors);
      out << p.centre.x() + profile.outer_radius[i] * std::cos(angle) << ' '
          << p.centre.y() + profile.outer_radius[i] * std::sin(angle) << ' ' << p.centre.z() << '\n';
    }
  // Cells: ring 0 as triangles (centre, two outer points), ring i > 0 as quads between the
  // circles i − 1 and i (the inner radius of ring i is the outer radius of ring i − 1).
  const auto on_circle = [&](std::size_t ring, std::size_t j) { return 1 + ring * sectors + j % sectors; };
  const std::size_t cells = rings * sectors;
  out << "POLYGONS " << cells << ' ' << sectors * 4 + (rings - 1) * sectors * 5 << '\n';
  for (std::size_t j = 0; j < sectors; ++j) out << "3 0 " << on_circle(0, j) << ' ' << on_circle(0, j + 1) << '\n';
  for (std::size_t i = 1; i < rings; ++i)
    for (std::size_t j = 0; j < sectors; ++j)
      out << "4 " << on_circle(i - 1, j) << ' ' << on_circle(i, j) << ' ' << on_circle(i, j + 1) << ' '
          << on_circle(i - 1, j + 1) << '\n';
  out << "CELL_DATA " << cells << "\nSCALARS pressure_mpa double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < rings; ++i)
    for (std::size_t j = 0; j < sectors; ++j) out << profile.mean_pressure[i] * 1e-6 << '\n';
  out << "SCALARS ring int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < rings; ++i)
    for (std::size_t j = 0; j < sectors; ++j) out << i << '\n';
  if (!model_pressure.empty()) {
    out << "SCALARS gaussian_fit_mpa double 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < rings; ++i)
      for (std::size_t j = 0; j < sectors; ++j) out << model_pressure[i] * 1e-6 << '\n';
  }
  require(bool(out), where, "writing failed (disk full?)", path);
}

}  // namespace moreau::io
