// SPDX-License-Identifier: MIT
// Legacy-VTK writer of the particles (ParaView, VisIt): one polydata file per written step
// with the centres as points and, per point, the radius [m], the velocity [m/s] and the
// material index (the phase in the jet). An observer: obs(world, report) writes every n-th
// step to <prefix>_<step>.vtk. No physics here.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <moreau/core/error.hpp>
#include <moreau/report/step_report.hpp>

namespace moreau::io {

struct vtk_writer_parameters {
  std::string prefix = "particles";  ///< path prefix of the files, e.g. "out/jet" [-]
  std::uint64_t every_n_steps = 1000; ///< write one file every n steps, ≥ 1 [-]
};

/// Writes the bodies of `w` to `path` (legacy VTK, ASCII polydata).
template <class World> void write_vtk(const std::string& path, const World& w) {
  std::ofstream out(path);
  require(bool(out), "moreau::io::write_vtk", "cannot open the file for writing", path);
  const auto& b = w.bodies();
  const std::size_t n = w.body_count();
  out.precision(9);
  out << "# vtk DataFile Version 3.0\nmoreau particles t=" << w.time() << "\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i) out << b.position[i].x() << ' ' << b.position[i].y() << ' ' << b.position[i].z() << '\n';
  out << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << w.bounding_radius(i) << '\n';  // a polyhedron's bounding sphere
  out << "SCALARS material int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << b.material[i] << '\n';
  out << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) out << b.velocity[i].x() << ' ' << b.velocity[i].y() << ' ' << b.velocity[i].z() << '\n';
}

/// Observer writing every n-th step.
class vtk_writer {
 public:
  explicit vtk_writer(vtk_writer_parameters p) : p_(std::move(p)) {
    require(p_.every_n_steps >= 1, "moreau::io::vtk_writer", "every_n_steps must be >= 1", p_.every_n_steps);
  }
  template <class World> void operator()(const World& w, const step_report&) {
    if (count_++ % p_.every_n_steps != 0) return;
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "_%06llu.vtk", static_cast<unsigned long long>(files_++));
    write_vtk(p_.prefix + suffix, w);
  }
  [[nodiscard]] std::uint64_t files_written() const noexcept { return files_; }

 private:
  vtk_writer_parameters p_;
  std::uint64_t count_ = 0, files_ = 0;
};

}  // namespace moreau::io
