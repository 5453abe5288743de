// SPDX-License-Identifier: MIT
// Shared by the two scenes of ../shared/scenes/README.md (canon deposit, jet impact) that
// Moreau runs beside YADE and LIGGGHTS: the sphere file (a `# key=value …` header, then
// `id x y z r` per line, SI units), the command line, the clocks of the stepping loop (wall
// and CPU), and the measures of a packing (bed height, solid fraction with the caps of cut
// spheres, largest overlap).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <moreau/moreau.hpp>

namespace moreau::bench {

/// The non-smooth default: signorini_coulomb + NLGS (QM/16, shuffled) + moreau_jean, with the
/// broad phase the peers use too: a Verlet list (LIGGGHTS "neighbor skin"), skin 0.3 r_max.
struct nscd_config : defaults<double> {
  using broad_phase = contact::verlet_list<>;
};

/// The compliant policy set LIGGGHTS and YADE run: Hertz–Mindlin + velocity Verlet.
struct hertz_mindlin_config : defaults<double> {
  using contact_law = contact::hertz_mindlin;
  using integrator = integrators::velocity_verlet;
  using broad_phase = contact::verlet_list<>;
};

/// Material of both scenes (../shared/scenes/README.md).
inline constexpr double scene_density = 2500.0;   ///< [kg/m³]
inline constexpr double scene_friction = 0.3;     ///< [-]
inline constexpr double scene_restitution = 0.5;  ///< [-]

/// Folder of the shipped scene files: the CMake definition when built by benchmarks/CMakeLists.txt,
/// otherwise ../shared/scenes beside the repository, found from this header's own path.
inline std::filesystem::path scenes_folder() {
#ifdef MOREAU_SHARED_DIR
  return std::filesystem::path(MOREAU_SHARED_DIR) / "scenes";
#else
  return std::filesystem::path(__FILE__).parent_path() / ".." / ".." / ".." / "shared" / "scenes";
#endif
}

/// One sphere of a scene file [m].
struct sphere_row {
  double x, y, z, radius;
};

/// A scene file: header numbers and spheres.
struct sphere_file {
  std::map<std::string, double> header;  ///< key=value pairs of the `#` line
  std::vector<sphere_row> spheres;

  /// Header number `key`; throws when the file does not give it.
  [[nodiscard]] double at(const std::string& key) const {
    const auto it = header.find(key);
    if (it == header.end()) throw std::runtime_error("scene file: header has no '" + key + "'");
    return it->second;
  }
};

inline sphere_file read_sphere_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open scene file " + path.string());
  sphere_file f;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::istringstream words(line.substr(1));
      std::string word;
      while (words >> word) {
        const auto eq = word.find('=');
        if (eq != std::string::npos) f.header[word.substr(0, eq)] = std::strtod(word.c_str() + eq + 1, nullptr);
      }
      continue;
    }
    std::istringstream row(line);
    long id;
    sphere_row s{};
    if (!(row >> id >> s.x >> s.y >> s.z >> s.radius)) throw std::runtime_error("bad line in " + path.string() + ": " + line);
    f.spheres.push_back(s);
  }
  if (f.header.count("N") && std::size_t(f.at("N")) != f.spheres.size())
    throw std::runtime_error("scene file " + path.string() + ": header N differs from the number of spheres");
  return f;
}

/// `--key value` options and bare `--flag`s.
class options {
 public:
  options(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      std::string key = argv[i];
      if (key.rfind("--", 0) != 0) throw std::runtime_error("unexpected argument '" + key + "' (options are --key value)");
      key = key.substr(2);
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        values_[key] = argv[++i];
      else
        values_[key] = "";
    }
  }
  [[nodiscard]] bool has(const std::string& key) const { return values_.count(key) != 0; }
  [[nodiscard]] std::string text(const std::string& key, const std::string& fallback) const {
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  [[nodiscard]] double number(const std::string& key, double fallback) const {
    const auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    char* end = nullptr;
    const double x = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0') throw std::runtime_error("--" + key + " needs a number, got '" + it->second + "'");
    return x;
  }
  /// Refuses options not in `known` (a typo would otherwise run the default silently).
  void only(const std::vector<std::string>& known) const {
    for (const auto& [key, value] : values_)
      if (std::find(known.begin(), known.end(), key) == known.end()) throw std::runtime_error("unknown option --" + key);
  }

 private:
  std::map<std::string, std::string> values_;
};

/// Wall and CPU (std::clock: this process) time since construction [s].
class loop_clock {
 public:
  loop_clock() : wall0_(std::chrono::steady_clock::now()), cpu0_(std::clock()) {}
  [[nodiscard]] double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  [[nodiscard]] double cpu_seconds() const { return double(std::clock() - cpu0_) / CLOCKS_PER_SEC; }

 private:
  std::chrono::steady_clock::time_point wall0_;
  std::clock_t cpu0_;
};

/// Volume of the sphere (centre height z, radius r) between the planes z0 < z1 [m³]:
/// ∫ π (r² − (s − z)²) ds over [max(z0, z − r), min(z1, z + r)] (caps of cut spheres).
inline double sphere_volume_between(double z, double r, double z0, double z1) {
  const double lo = std::max(z0, z - r), hi = std::min(z1, z + r);
  if (hi <= lo) return 0;
  const auto primitive = [&](double s) { return math::pi<double> * (r * r * (s - z) - std::pow(s - z, 3) / 3); };
  return primitive(hi) - primitive(lo);
}

/// Largest overlap of the packing, recomputed from the body positions [m]: sphere–sphere
/// r_a + r_b − ‖x_a − x_b‖, sphere–floor r − z (floor z = 0), sphere–tube ρ + r − R_c. O(N²):
/// a check after the run, outside the timed loop.
template <class Store> double largest_overlap(const Store& b, double tube_radius) {
  const std::size_t n = b.size();
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& xi = b.position[i];
    const double ri = b.shape[i].radius;
    worst = std::max(worst, ri - double(xi.z()));
    worst = std::max(worst, std::hypot(double(xi.x()), double(xi.y())) + ri - tube_radius);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double reach = ri + b.shape[j].radius;
      const auto d = (b.position[j] - xi).eval();
      if (std::abs(d.z()) >= reach) continue;
      const double dist2 = double(d.squaredNorm());
      if (dist2 < reach * reach) worst = std::max(worst, reach - std::sqrt(dist2));
    }
  }
  return worst;
}

}  // namespace moreau::bench
