// SPDX-License-Identifier: MIT
// A folder of finished runs, so that a study killed half-way (kill -9, a full disk, a crashed
// rank) loses only the runs in flight: each (point, seed) run is written as it finishes, to a
// file of its own, atomically (written beside, then renamed), and a rerun of the same study takes
// what is there instead of flying it again. A file holds the Config's policy signature, every
// jet_parameters field as text and the run's bytes (run_transfer.hpp); one run with other
// parameters or policies is refused with the first field that differs named, never mixed in.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <typeinfo>
#include <utility>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/io/checkpoint.hpp>
#include <moreau/jet/jet_run.hpp>
#include <moreau/jet/run_transfer.hpp>

namespace moreau::jet {

/// Every field of `p` as (name, text), numbers to 17 digits: what makes two runs the same run.
[[nodiscard]] inline std::vector<std::pair<std::string, std::string>> parameter_rows(const jet_parameters& p) {
  std::vector<std::pair<std::string, std::string>> rows;
  const auto number = [&](const char* name, double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    rows.emplace_back(name, text);
  };
  const auto whole = [&](const char* name, std::uint64_t v) { rows.emplace_back(name, std::to_string(v)); };
  number("canon_diameter", p.canon_diameter);
  number("bead_diameter_min", p.bead_diameter_min);
  number("bead_diameter_max", p.bead_diameter_max);
  number("column_height", p.column_height);
  whole("bead_count", p.bead_count);
  number("abrasive_volume_ratio", p.abrasive_volume_ratio);
  number("abrasive_density", p.abrasive_density);
  number("water_density", p.water_density);
  number("pressure", p.pressure);
  number("velocity_coefficient", p.velocity_coefficient);
  number("exit_velocity", p.exit_velocity);
  number("air_density", p.air_density);
  number("drag_coefficient", p.drag_coefficient);
  number("standoff", p.standoff);
  number("abrasive_friction", p.abrasive_friction);
  number("water_friction", p.water_friction);
  if (p.target_friction)
    number("target_friction", *p.target_friction);
  else
    rows.emplace_back("target_friction", "unset");
  whole("canon_in_flight", p.canon_in_flight);
  whole("record_impacts", p.record_impacts);
  number("theta", p.theta);
  number("time_step", p.time_step);
  number("displacement_fraction", p.displacement_fraction);
  number("tolerance", p.tolerance);
  whole("sweeps_per_check", std::uint64_t(p.sweeps_per_check));
  whole("max_checks", std::uint64_t(p.max_checks));
  number("settle_time_step", p.settle_time_step);
  whole("settle_max_steps", std::uint64_t(p.settle_max_steps));
  number("settle_energy_ratio", p.settle_energy_ratio);
  number("sink_radius", p.sink_radius);
  number("stop_speed_fraction", p.stop_speed_fraction);
  number("stop_time", p.stop_time);
  number("end_time", p.end_time);
  whole("grains.vertex_count", std::uint64_t(p.grains.vertex_count));
  number("grains.aspect_middle", p.grains.aspect_middle);
  number("grains.aspect_short", p.grains.aspect_short);
  number("canon_flow.tube_length", p.canon_flow.tube_length);
  whole("canon_flow.profile", std::uint64_t(p.canon_flow.profile));
  number("canon_flow.exponent", p.canon_flow.exponent);
  number("canon_flow.entry_speed", p.canon_flow.entry_speed);
  number("canon_flow.water_drag_coefficient", p.canon_flow.water_drag_coefficient);
  whole("canon_flow.exit_rings", std::uint64_t(p.canon_flow.exit_rings));
  number("canon_flow.max_time_factor", p.canon_flow.max_time_factor);
  number("rings.ring_width", p.rings.ring_width);
  number("rings.max_radius", p.rings.max_radius);
  whole("seed", p.seed);
  return rows;
}

/// The folder of a study's finished runs. `policies` names the Config (run_store_for<Config>).
class run_store {
 public:
  run_store(std::filesystem::path folder, std::string policies)
      : folder_(std::move(folder)), policies_(std::move(policies)) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    require(!ec && std::filesystem::is_directory(folder_), "moreau::jet::run_store",
            "cannot create the folder of finished runs", folder_.string());
  }

  [[nodiscard]] const std::filesystem::path& folder() const noexcept { return folder_; }

  /// The file of the run with parameters `p`: h, Cv and seed in the name.
  [[nodiscard]] std::filesystem::path file_of(const jet_parameters& p) const {
    char name[96];
    std::snprintf(name, sizeof name, "run_h%.6g_cv%.6g_seed%llu.run", p.standoff * 1e3, p.abrasive_volume_ratio * 100,
                  static_cast<unsigned long long>(p.seed));
    return folder_ / name;
  }

  /// The finished run with parameters `p`, if its file is there; throws moreau::error naming the
  /// file and the first field (or the policies) that differ from `p`, or what is wrong in it.
  [[nodiscard]] std::optional<jet_run> load(const jet_parameters& p) const {
    const std::filesystem::path file = file_of(p);
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = file.string();
    constexpr const char* where = "moreau::jet::run_store";
    std::size_t at = 0;
    const auto line = [&]() {
      const std::size_t end = bytes.find('\n', at);
      require(end != std::string::npos, where, "the file ends inside its header (not a finished run)", name);
      std::string l = bytes.substr(at, end - at);
      at = end + 1;
      return l;
    };
    require(line() == magic, where, "not a file of finished runs (or another version)", name);
    const std::string policies = line();
    require(policies == "policies " + policies_, where,
            "was run by a program of other policies; remove it or use another folder", name);
    for (const auto& [field, text] : parameter_rows(p)) {
      const std::string stored = line();
      const std::string expected = field + "=" + text;
      if (stored != expected)
        throw error(where, "was run with " + stored + " where this run has " + expected +
                               ": remove the file or use another folder; file",
                    name);
    }
    require(line() == "run", where, "the file's parameters do not end where expected", name);
    return unpack_run(std::string_view(bytes).substr(at), p, name);
  }

  /// Writes `run` to its file: to a temporary file first, renamed over, so that a process killed
  /// while writing leaves either no file or a whole one.
  void save(const jet_run& run) const {
    const std::filesystem::path file = file_of(run.parameters);
    std::filesystem::path partial = file;
    partial += ".partial";
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      require(bool(out), "moreau::jet::run_store", "cannot write the file", partial.string());
      out << magic << '\n' << "policies " << policies_ << '\n';
      for (const auto& [field, text] : parameter_rows(run.parameters)) out << field << '=' << text << '\n';
      out << "run\n";
      const std::string bytes = pack_run(run);
      out.write(bytes.data(), std::streamsize(bytes.size()));
      out.flush();
      require(bool(out), "moreau::jet::run_store", "could not write the whole file (disk full?)", partial.string());
    }
    std::error_code ec;
    std::filesystem::rename(partial, file, ec);
    require(!ec, "moreau::jet::run_store", "cannot rename the finished run into place", file.string());
  }

 private:
  static constexpr const char* magic = "moreau finished jet run, version 1";
  std::filesystem::path folder_;
  std::string policies_;
};

/// The store of `folder` for runs of `Config`.
template <class Config> [[nodiscard]] run_store run_store_for(std::filesystem::path folder) {
  return run_store(std::move(folder), io::config_signature<Config>() + typeid(Config).name());
}

}  // namespace moreau::jet
