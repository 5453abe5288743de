// SPDX-License-Identifier: MIT
// The flagship program: the abrasive water-jet model of Laniel et al. (2017) on the reference
// scene of MODEL.md §7 — a few hundred beads deposited and settled in the 0.76 mm canon,
// launched at v0 = 0.98 sqrt(2p/ρ_w), slowed by air past the exit, hitting the target at
// stand-off h; then the pressure footprint: plateau window, ring pressures, Gaussian fit with F
// forced (ring 0 out), correlation, eq. 5 and its mass-conservation variant. Every number used
// is printed, and what the run cost beside how accurate it was. `awj_jet --help` lists the
// options; `--study paper --seeds 3` runs the paper's parameter study into study.csv.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <moreau/io/vtk.hpp>
#include <moreau/jet.hpp>

#include "plots.hpp"

namespace {

using moreau::jet::jet_parameters;

// ---- command line -------------------------------------------------------------------

struct option {
  const char* flag;
  const char* unit;
  const char* help;
  double scale;  // command-line unit → SI
  double min, max;
  std::function<double&(jet_parameters&)> field;
};

std::vector<option> numeric_options() {
  return {
      {"--h", "mm", "stand-off h, exit plane to target", 1e-3, 0, 100, [](jet_parameters& p) -> double& { return p.standoff; }},
      {"--cv", "%", "abrasive volume ratio Cv", 1e-2, 0, 50, [](jet_parameters& p) -> double& { return p.abrasive_volume_ratio; }},
      {"--pressure", "MPa", "water static pressure p (v0 = C_vel sqrt(2p/rho_w))", 1e6, 1, 1000, [](jet_parameters& p) -> double& { return p.pressure; }},
      {"--v0", "m/s", "exit velocity, overrides --pressure (0 = from p)", 1, 0, 2000, [](jet_parameters& p) -> double& { return p.exit_velocity; }},
      {"--cvel", "-", "velocity coefficient C_vel", 1, 0.5, 1, [](jet_parameters& p) -> double& { return p.velocity_coefficient; }},
      {"--canon-diameter", "mm", "canon (focusing tube) inner diameter D", 1e-3, 0.1, 10, [](jet_parameters& p) -> double& { return p.canon_diameter; }},
      {"--d-min", "mm", "smallest bead diameter (uniform by number)", 1e-3, 0.01, 5, [](jet_parameters& p) -> double& { return p.bead_diameter_min; }},
      {"--d-max", "mm", "largest bead diameter (< D/3 advised)", 1e-3, 0.01, 5, [](jet_parameters& p) -> double& { return p.bead_diameter_max; }},
      {"--column", "mm", "intended settled column height (sets the bead count)", 1e-3, 0.2, 100, [](jet_parameters& p) -> double& { return p.column_height; }},
      {"--rho-abrasive", "kg/m3", "garnet density", 1, 100, 30000, [](jet_parameters& p) -> double& { return p.abrasive_density; }},
      {"--rho-water", "kg/m3", "water density", 1, 100, 30000, [](jet_parameters& p) -> double& { return p.water_density; }},
      {"--rho-air", "kg/m3", "air density (0 = no drag)", 1, 0, 100, [](jet_parameters& p) -> double& { return p.air_density; }},
      {"--cd", "-", "drag coefficient C_d", 1, 0, 5, [](jet_parameters& p) -> double& { return p.drag_coefficient; }},
      {"--mu-abrasive", "-", "friction abrasive-abrasive and abrasive-wall", 1, 0, 10, [](jet_parameters& p) -> double& { return p.abrasive_friction; }},
      {"--mu-water", "-", "friction of any pair with a water bead", 1, 0, 10, [](jet_parameters& p) -> double& { return p.water_friction; }},
      {"--theta", "-", "Moreau-Jean theta", 1, 0.5, 1, [](jet_parameters& p) -> double& { return p.theta; }},
      {"--dt", "s", "time step (0 = v0 dt = displacement fraction x r_min)", 1, 0, 1e-3, [](jet_parameters& p) -> double& { return p.time_step; }},
      {"--dt-fraction", "-", "v0 dt / r_min when --dt is 0", 1, 1e-4, 0.5, [](jet_parameters& p) -> double& { return p.displacement_fraction; }},
      {"--tol", "-", "NLGS QM/16 tolerance", 1, 1e-12, 1, [](jet_parameters& p) -> double& { return p.tolerance; }},
      {"--ring-width", "mm", "ring width", 1e-3, 0.001, 10, [](jet_parameters& p) -> double& { return p.rings.ring_width; }},
      {"--ring-max", "mm", "rings out to this radius", 1e-3, 0.01, 100, [](jet_parameters& p) -> double& { return p.rings.max_radius; }},
      {"--sink-radius", "mm", "beads beyond this distance from the axis are removed", 1e-3, 0.1, 1000, [](jet_parameters& p) -> double& { return p.sink_radius; }},
      {"--end-time", "s", "flight time simulated (0 = (h + 2.5 H_s)/v0)", 1, 0, 1, [](jet_parameters& p) -> double& { return p.end_time; }},
  };
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "awj_jet: %s (see awj_jet --help)\n", message.c_str());
  std::exit(2);
}

double parse_number(const std::string& flag, const char* text, double min, double max) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    fail(flag + ": '" + text + "' is not a number");
  if (v < min || v > max)
    fail(flag + ": " + text + " is outside the accepted range [" + moreau::detail::to_text(min) + ", " +
         moreau::detail::to_text(max) + "]");
  return v;
}

void print_help() {
  const jet_parameters defaults;
  std::printf("awj_jet: the abrasive water-jet model (Laniel et al. 2017) on the reference scene of MODEL.md s. 7\n\n"
              "usage: awj_jet [options]\n\n");
  for (const auto& o : numeric_options()) {
    jet_parameters d = defaults;
    std::printf("  %-18s %-6s %s (default %g)\n", o.flag, o.unit, o.help, o.field(d) / o.scale);
  }
  std::printf("  %-18s %-6s %s\n", "--seed", "-", "seed of every random choice (default 1)");
  std::printf("  %-18s %-6s %s\n", "--mu-target", "-", "friction bead-target (default: the pair rule, --mu-water for water beads)");
  std::printf("  %-18s %-6s %s (default %d)\n", "--canon-in-flight", "0/1", "the canon stays a wall during the flight (0: withdrawn at launch)", int(defaults.canon_in_flight));
  std::printf("  %-18s %-6s %s\n", "--seeds", "-", "samples per point: an ensemble, mean and spread (default 1)");
  std::printf("  %-18s %-6s %s\n", "--study", "paper", "the paper's parameter study: Cv = 0 at h = 0, 3 .. 10 mm; h = 10 mm at Cv = 1 .. 5 %");
  std::printf("  %-18s %-6s %s\n", "--jobs", "-", "study points run in parallel (default: the core count)");
  std::printf("  %-18s %-6s %s\n", "--out", "dir", "folder of every file written (default .)");
  std::printf("  %-18s %-6s %s\n", "--csv", "file", "write F(t) of a single run as t_s,F_N");
  std::printf("  %-18s %-6s %s\n", "--plots", "", "single run: rings.csv, force.csv and, with gnuplot, rings.png, force.png (a study always plots)");
  std::printf("  %-18s %-6s %s\n", "--diagnostics", "", "sample the impact: stagnant zone, axial speed and packing on the axis, outflow, jet radius in flight (impact_*.csv, rings_t.csv: ring pressures against t; PNGs with gnuplot)");
  std::printf("  %-18s %-6s %s\n", "--vtk", "prefix", "write the particles (<prefix>_NNNNNN.vtk) and the target pressure field (<prefix>_target_*.vtk) for ParaView");
  std::printf("  %-18s %-6s %s\n", "--vtk-every", "-", "steps between two VTK files (default 500)");
  std::printf("  %-18s %-6s %s\n", "--help", "", "this list");
}

// ---- one study point ------------------------------------------------------------------

struct point_result {
  double h_mm = 0, cv_percent = 0;
  moreau::jet::ensemble_result ensemble;
  std::vector<moreau::jet::jet_run> runs;  // sensor data kept for the ring profiles
  std::vector<moreau::jet::impact_summary> impact;  // per seed, with --diagnostics
  std::vector<moreau::jet::impact_diagnostics> diagnostics;
  double wall_s = 0;
};

moreau::jet::impact_diagnostics_parameters diagnostics_parameters(const jet_parameters& p) {
  return {.standoff = p.standoff, .canon_radius = p.canon_diameter / 2, .exit_velocity = p.launch_velocity(),
          .mean_diameter = 0.5 * (p.bead_diameter_min + p.bead_diameter_max)};
}

// Observer of one flight: the user's and, with diagnostics, the impact sampler.
template <class Observer> struct flight_observer {
  Observer& user;
  moreau::jet::impact_diagnostics* impact;
  template <class World> void operator()(const World& w, const moreau::step_report& r) {
    user(w, r);
    if (impact) (*impact)(w, r);
  }
};

template <class Progress, class Observer = moreau::null_observer>
point_result run_point(jet_parameters p, int seeds, bool diagnostics, Progress&& progress, Observer&& observer = {}) {
  point_result out;
  out.h_mm = p.standoff * 1e3;
  out.cv_percent = p.abrasive_volume_ratio * 100;
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t first_seed = p.seed;
  std::vector<moreau::jet::jet_result> results;
  for (int k = 0; k < seeds; ++k) {
    p.seed = first_seed + std::uint64_t(k);
    std::optional<moreau::jet::impact_diagnostics> impact;
    if (diagnostics) impact.emplace(diagnostics_parameters(p));
    flight_observer<std::remove_reference_t<Observer>> both{observer, impact ? &*impact : nullptr};
    out.runs.push_back(moreau::jet::run_jet(p, [&](double f) { progress((k + f) / seeds); }, both));
    results.push_back(moreau::jet::analyze(out.runs.back()));
    if (impact) {
      out.impact.push_back(impact->summarize(results.back().profile.window_begin, results.back().profile.window_end));
      out.diagnostics.push_back(std::move(*impact));
    }
  }
  out.ensemble = moreau::jet::summarize_ensemble(std::move(results));
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

moreau::jet::fluid_limit_ratios fluid_ratios(const point_result& r) {
  return moreau::jet::point_fluid_ratios(r.runs, r.ensemble);
}

// Mean over the seeds of one impact figure.
template <class Field> double impact_mean(const point_result& r, Field field) {
  double sum = 0;
  for (const auto& s : r.impact) sum += field(s);
  return r.impact.empty() ? std::nan("") : sum / double(r.impact.size());
}

double force_share_outside(const point_result& r) {
  return moreau::jet::point_force_share_outside(r.runs, r.ensemble);
}

// One line of figures of a point: the pooled footprint of its seeds (fit of the seed-averaged
// ring profile), standard errors, and the fluid-limit ratios.
void print_result_line(const point_result& r) {
  std::printf("%s\n", moreau::jet::result_line(r.runs, r.ensemble, r.wall_s).c_str());
  if (!r.impact.empty())
    std::printf("impact: stagnant zone %.1f beads, height %.3f mm, width %.3f mm; deceleration length on the axis "
                "%.3f mm; jet radius in flight %.3f mm (first bin) -> %.3f mm (last bin)\n",
                impact_mean(r, [](const auto& s) { return s.stagnant_count; }),
                1e3 * impact_mean(r, [](const auto& s) { return s.stagnant_height; }),
                1e3 * impact_mean(r, [](const auto& s) { return s.stagnant_width; }),
                1e3 * impact_mean(r, [](const auto& s) { return s.deceleration_length; }),
                1e3 * impact_mean(r, [](const auto& s) { return s.flight_radius.front(); }),
                1e3 * impact_mean(r, [](const auto& s) {
                  double last = std::nan("");
                  for (const double x : s.flight_radius)
                    if (!std::isnan(x)) last = x;
                  return last;
                }));
  std::fflush(stdout);
}

void write_study_row(std::ostream& os, const point_result& r) {
  const auto& e = r.ensemble;
  const auto& pooled = e.pooled;
  double window_start = 0, window_end = 0;
  for (const auto& run : e.runs) {
    window_start += run.profile.window_begin / double(e.runs.size());
    window_end += run.profile.window_end / double(e.runs.size());
  }
  const auto fluid = fluid_ratios(r);
  char line[768];
  std::snprintf(line, sizeof line,
                "%.3f,%.3f,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.6g,"
                "%.6g,%zu,%.2f\n",
                r.h_mm, r.cv_percent, e.runs.size(), pooled.profile.mean_force, pooled.force_standard_error,
                pooled.fit.gaussian_radius * 1e3, pooled.gaussian_radius_standard_error * 1e3,
                pooled.fit.peak_pressure * 1e-6, pooled.peak_pressure_standard_error * 1e-6,
                pooled.fit.correlation_percent, pooled.correlation_standard_error, e.force.standard_deviation,
                e.gaussian_radius.standard_deviation * 1e3, e.peak_pressure.standard_deviation * 1e-6,
                fluid.gaussian_radius_ratio, fluid.peak_pressure_ratio, force_share_outside(r),
                pooled.profile.mean_pressure.front() * 1e-6, window_start * 1e6, window_end * 1e6,
                e.runs.front().force_eq5, e.runs.front().force_mass_conservation, r.runs.front().sample.beads,
                r.wall_s);
  os << line;
}
constexpr const char* study_header =
    "h_mm,cv_percent,seeds,force_n,force_se_n,rg_mm,rg_se_mm,pmax_mpa,pmax_se_mpa,correlation_percent,"
    "correlation_se_percent,force_seed_sd_n,rg_seed_sd_mm,pmax_seed_sd_mpa,rg_fluid_ratio,pmax_fluid_ratio,"
    "force_outside_2R,ring0_mpa,window_start_us,window_end_us,force_eq5_n,force_mass_conservation_n,beads,wall_s\n";

// Ring profile of a point: P̄_i averaged over its seeds, with the fit of that mean profile.
void write_rings(const std::filesystem::path& file, const point_result& r) {
  const auto& pooled = r.ensemble.pooled;
  std::ofstream out(file);
  out << "r_mid_mm,pressure_mpa,fit_mpa,used\n";
  for (std::size_t i = 0; i < pooled.profile.mean_pressure.size(); ++i)
    out << 0.5e3 * (pooled.profile.inner_radius[i] + pooled.profile.outer_radius[i]) << ','
        << pooled.profile.mean_pressure[i] * 1e-6 << ',' << pooled.fit.model_pressure[i] * 1e-6 << ','
        << (i >= 1 ? 1 : 0) << '\n';
}

// Ring pressures of one run against time, in bins of `bin` seconds: the paper's Fig. 5 per ring.
void write_ring_history(const std::filesystem::path& file, const moreau::jet::jet_run& run, double bin) {
  const auto& sensor = *run.sensor;
  const auto& rings = sensor.rings();
  std::ofstream out(file);
  out << "t_us";
  for (std::size_t i = 0; i < rings.ring_count(); ++i) out << ",ring" << i << "_mpa";
  out << '\n';
  std::vector<double> sum(rings.ring_count(), 0.0);
  double start = sensor.times().front() - run.time_step;
  for (std::size_t s = 0; s <= sensor.step_count(); ++s) {
    if (s == sensor.step_count() || sensor.times()[s] - start > bin) {
      const double duration = (s == 0 ? run.time_step : sensor.times()[s - 1] - start);
      out << 1e6 * (start + 0.5 * duration);
      for (std::size_t i = 0; i < sum.size(); ++i) out << ',' << sum[i] / (duration * rings.area(i)) * 1e-6;
      out << '\n';
      if (s == sensor.step_count()) break;
      std::fill(sum.begin(), sum.end(), 0.0);
      start = sensor.times()[s - 1];
    }
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += sensor.ring_impulse(s, i);
  }
}

void print_details(const moreau::jet::jet_run& run, const moreau::jet::jet_result& r) {
  const auto& s = run.sample;
  std::printf("sample: %zu beads (%zu dropped by the deposit); deposit phi %.3f; settled %s in %d steps; "
              "H_s = %.3f mm, V = %.4g mm3, phi = %.3f\n",
              s.beads, s.dropped, s.deposit_packing_fraction, s.settled ? "yes" : "no (step cap)", s.settle_steps,
              s.height * 1e3, s.volume * 1e9, s.packing_fraction);
  std::printf("phases: %zu abrasive beads, Cv achieved %.3f %%, water-bead density %.1f kg/m3 (eq. M), mixture %.1f "
              "kg/m3; KS distance %.3f (5 %% critical %.3f): granulometry %s\n",
              s.phases.abrasive_count, 100 * s.phases.achieved_volume_ratio, s.phases.water_bead_density,
              s.phases.mixture_density, s.phases.ks_distance, s.phases.ks_critical,
              s.phases.granulometry_matches() ? "matches" : "DIFFERS");
  std::printf("flight: v0 %.2f m/s, dt %.3g s, mean drag length %.3f m, %zu beads removed by the sinks\n",
              run.exit_velocity, run.time_step, s.mean_drag_length, run.beads_removed);
  std::printf("footprint: window [%.3f, %.3f] us (plateau level %.2f N), F = %.3f N (%.3f N inside %.1f mm)\n",
              r.profile.window_begin * 1e6, r.profile.window_end * 1e6, r.window.level, r.profile.mean_force,
              r.profile.mean_force_in_rings, run.parameters.rings.max_radius * 1e3);
  std::printf("  ring   r_in mm   P_mean MPa   Gauss MPa\n");
  for (std::size_t i = 0; i < r.profile.mean_pressure.size(); ++i)
    std::printf("  %4zu   %7.2f   %10.3f   %9.3f%s\n", i, r.profile.inner_radius[i] * 1e3,
                r.profile.mean_pressure[i] * 1e-6, r.fit.model_pressure[i] * 1e-6, i == 0 ? "   (excluded)" : "");
  std::printf("fit (F forced): rG = %.4f mm, Pmax = F/(pi rG^2) = %.2f MPa, correlation %.2f %% (Pearson), R2 %.4f\n",
              r.fit.gaussian_radius * 1e3, r.fit.peak_pressure * 1e-6, r.fit.correlation_percent, r.fit.r_squared);
  std::printf("predictors: eq. 5 F = %.3f N; mass conservation F = %.3f N; momentum balance F/(rho S v0 v(h)) = "
              "%.3f\n",
              r.force_eq5, r.force_mass_conservation, r.momentum_balance);
  std::printf("window sensitivity (+-30 %% duration): rG %.1f %%, Pmax %.1f %%\n",
              100 * r.gaussian_radius_sensitivity.max_relative_deviation,
              100 * r.peak_pressure_sensitivity.max_relative_deviation);
  std::printf("cost: deposit %.2f s, settling %.2f s, flight %.2f s\n", run.deposit_seconds, run.settle_seconds,
              run.flight_seconds);
  moreau::print_table(std::cout, run.flight);
}

}  // namespace

int main(int argc, char** argv) {
  jet_parameters p;
  int seeds = 1;
  bool study = false;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::filesystem::path out_dir = ".";
  std::string csv, vtk_prefix;
  double vtk_every = 500;
  bool plots = false, diagnostics = false;
  const auto options = numeric_options();
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--help" || flag == "-h") {
      print_help();
      return 0;
    }
    bool known = false;
    for (const auto& o : options)
      if (flag == o.flag) {
        o.field(p) = o.scale * parse_number(flag, value(), o.min, o.max);
        known = true;
      }
    if (known) continue;
    if (flag == "--seed") p.seed = static_cast<std::uint64_t>(parse_number(flag, value(), 0, 1e15));
    else if (flag == "--mu-target") p.target_friction = parse_number(flag, value(), 0, 10);
    else if (flag == "--canon-in-flight") p.canon_in_flight = parse_number(flag, value(), 0, 1) != 0;
    else if (flag == "--seeds") seeds = static_cast<int>(parse_number(flag, value(), 1, 1000));
    else if (flag == "--jobs") jobs = static_cast<unsigned>(parse_number(flag, value(), 1, 256));
    else if (flag == "--out") out_dir = value();
    else if (flag == "--csv") csv = value();
    else if (flag == "--plots") plots = true;
    else if (flag == "--diagnostics") diagnostics = true;
    else if (flag == "--vtk") vtk_prefix = value();
    else if (flag == "--vtk-every") vtk_every = parse_number(flag, value(), 1, 1e9);
    else if (flag == "--study") {
      const std::string what = value();
      if (what != "paper") fail("--study: '" + what + "' is not a known study (accepted: paper)");
      study = true;
    } else fail("unknown option '" + flag + "'");
  }
  try {
    p.validate();
    const jet_parameters& q = p;
    std::printf("parameters (MODEL.md s. 7 unless set): D = %.3f mm, beads U[%.3f, %.3f] mm, column %.1f mm, Cv %.2f %%, "
                "p = %.1f MPa -> v0 = %.2f m/s, h = %.2f mm, rho_air %.3f, C_d %.2f, mu %.2f/%.2f, theta %.2f, QM/16 %.3g, "
                "seed %llu\n",
                q.canon_diameter * 1e3, q.bead_diameter_min * 1e3, q.bead_diameter_max * 1e3, q.column_height * 1e3,
                100 * q.abrasive_volume_ratio, q.pressure * 1e-6, q.launch_velocity(), q.standoff * 1e3, q.air_density,
                q.drag_coefficient, q.abrasive_friction, q.water_friction, q.theta, q.tolerance,
                static_cast<unsigned long long>(q.seed));
    std::filesystem::create_directories(out_dir);
    const bool terminal = isatty(fileno(stderr)) != 0;

    if (study) {
      std::vector<jet_parameters> points;
      for (const double h : {0.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0}) {
        points.push_back(p);
        points.back().standoff = 1e-3 * h;
        points.back().abrasive_volume_ratio = 0;
      }
      for (const double cv : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}) {
        points.push_back(p);
        points.back().standoff = 10e-3;
        points.back().abrasive_volume_ratio = 1e-2 * cv;
      }
      std::vector<point_result> results(points.size());
      std::atomic<std::size_t> next{0}, done{0};
      std::mutex print;
      const auto t0 = std::chrono::steady_clock::now();
      const auto worker = [&] {
        for (std::size_t k = next++; k < points.size(); k = next++) {
          results[k] = run_point(points[k], seeds, diagnostics, [](double) {});
          const std::lock_guard lock(print);
          print_result_line(results[k]);
          if (terminal) std::fprintf(stderr, "[study %zu/%zu]\n", ++done, points.size());
        }
      };
      std::vector<std::thread> pool;
      for (unsigned j = 0; j < std::min<std::size_t>(jobs, points.size()); ++j) pool.emplace_back(worker);
      for (auto& t : pool) t.join();
      std::ofstream out(out_dir / "study.csv");
      out << study_header;
      for (const auto& r : results) {
        write_study_row(out, r);
        char name[64], title[96];
        std::snprintf(name, sizeof name, "rings_h%g_cv%g.csv", r.h_mm, r.cv_percent);
        write_rings(out_dir / name, r);
        std::snprintf(title, sizeof title, "ring pressures, h = %g mm, Cv = %g %%, %zu seeds", r.h_mm, r.cv_percent,
                      r.runs.size());
        awj_plots::ring_profile(out_dir, name, title);
      }
      out.close();
      awj_plots::study(out_dir);
      std::printf("study: %zu points x %d seeds on %u jobs in %.1f s; wrote %s\n", points.size(), seeds, jobs,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  (out_dir / "study.csv").string().c_str());
      return 0;
    }

    const auto progress = [&](double f) {
      if (terminal) std::fprintf(stderr, "\r[flight %3.0f %%]%s", 100 * f, f >= 1 ? "\n" : "");
    };
    const point_result r =
        vtk_prefix.empty()
            ? run_point(p, seeds, diagnostics, progress)
            : run_point(p, seeds, diagnostics, progress,
                        moreau::io::vtk_writer({.prefix = (out_dir / vtk_prefix).string(),
                                                .every_n_steps = static_cast<std::uint64_t>(vtk_every)}));
    if (seeds == 1) {
      print_details(r.runs.front(), r.ensemble.runs.front());
    } else {
      for (std::size_t k = 0; k < r.ensemble.runs.size(); ++k)
        std::printf("seed %llu: F = %.3f N, rG = %.4f mm, Pmax = %.2f MPa, correlation %.2f %%\n",
                    static_cast<unsigned long long>(p.seed + k), r.ensemble.runs[k].profile.mean_force,
                    r.ensemble.runs[k].fit.gaussian_radius * 1e3, r.ensemble.runs[k].fit.peak_pressure * 1e-6,
                    r.ensemble.runs[k].fit.correlation_percent);
      const auto& e = r.ensemble;
      std::printf("per seed (mean, sd): F = %.3f, %.3f N; rG = %.4f, %.4f mm; Pmax = %.2f, %.2f MPa\n",
                  e.force.mean, e.force.standard_deviation, e.gaussian_radius.mean * 1e3,
                  e.gaussian_radius.standard_deviation * 1e3, e.peak_pressure.mean * 1e-6,
                  e.peak_pressure.standard_deviation * 1e-6);
      std::printf("ensemble of %d, seed-averaged rings fitted: F = %.3f +- %.3f N, rG = %.4f +- %.4f mm, Pmax = %.2f "
                  "+- %.2f MPa, correlation %.2f %% (+- standard errors)\n",
                  seeds, e.pooled.profile.mean_force, e.pooled.force_standard_error, e.pooled.fit.gaussian_radius * 1e3,
                  e.pooled.gaussian_radius_standard_error * 1e3, e.pooled.fit.peak_pressure * 1e-6,
                  e.pooled.peak_pressure_standard_error * 1e-6, e.pooled.fit.correlation_percent);
    }
    print_result_line(r);
    if (diagnostics) {
      {  // closed before gnuplot reads them
        std::ofstream history(out_dir / "impact_history.csv"), profiles(out_dir / "impact_profiles.csv");
        r.diagnostics.front().write_history_csv(history);
        moreau::jet::impact_diagnostics::write_profiles_csv(profiles, r.impact.front());
      }
      write_ring_history(out_dir / "rings_t.csv", r.runs.front(), 0.5e-6);
      for (std::size_t k = 1; k < r.runs.size(); ++k)
        write_ring_history(out_dir / ("rings_t_seed" + std::to_string(p.seed + k) + ".csv"), r.runs[k], 0.5e-6);
      awj_plots::impact(out_dir);
      std::printf("diagnostics: wrote impact_history.csv, impact_profiles.csv, rings_t.csv (first seed)%s\n",
                  r.runs.size() > 1 ? " and rings_t_seed<N>.csv (the others)" : "");
    }
    if (plots && csv.empty()) csv = "force.csv";
    if (!csv.empty()) {
      std::ofstream out(out_dir / csv);
      moreau::require(bool(out), "awj_jet", "cannot write the CSV file", csv);
      out << "t_s,F_N\n";
      out.precision(10);
      const auto& sensor = *r.runs.front().sensor;
      for (std::size_t k = 0; k < sensor.step_count(); ++k) out << sensor.times()[k] << ',' << sensor.forces()[k] << '\n';
    }
    if (plots) {
      write_rings(out_dir / "rings.csv", r);
      char title[96];
      std::snprintf(title, sizeof title, "ring pressures, h = %g mm, Cv = %g %%", r.h_mm, r.cv_percent);
      awj_plots::ring_profile(out_dir, "rings.csv", title);
      const auto& window = r.ensemble.runs.front().profile;
      awj_plots::force_history(out_dir, csv, window.window_begin, window.window_end, window.mean_force);
    }
    if (!vtk_prefix.empty()) {
      const auto files = moreau::jet::write_target_field_vtk((out_dir / vtk_prefix).string(),
                                                             static_cast<std::uint64_t>(vtk_every), r.runs.front(),
                                                             r.ensemble.runs.front());
      std::printf("vtk: wrote %llu target pressure files %s_target_*.vtk beside the particle files\n",
                  static_cast<unsigned long long>(files), (out_dir / vtk_prefix).string().c_str());
    }
    return 0;
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "awj_jet: %s\n", e.what());
    return 2;
  }
}
