// SPDX-License-Identifier: MIT
// The flagship program: the abrasive water-jet model of Laniel et al. (2017) on the reference
// scene of MODEL.md §7 — a few hundred beads deposited and settled in the 0.76 mm canon,
// launched at v0 = 0.98 sqrt(2p/ρ_w), slowed by air past the exit, hitting the target at
// stand-off h; then the pressure footprint: plateau window, ring pressures, Gaussian fit with F
// forced (ring 0 out), correlation, eq. 5 and its mass-conservation variant. Every number used
// is printed, and what the run cost beside how accurate it was. `awj_jet --help` lists the
// options; `--study paper --seeds 3` runs the paper's parameter study into study.csv. Built with
// MOREAU_ENABLE_MPI, `mpirun -n K awj_jet --study paper …` spreads the study's runs over K ranks.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include <moreau/io/vtk.hpp>
#include <moreau/jet.hpp>

#include "plots.hpp"

namespace {

namespace jet = moreau::jet;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "awj_jet: %s (see awj_jet --help)\n", message.c_str());
  std::exit(2);
}

void print_help() {
  std::printf("awj_jet: the abrasive water-jet model (Laniel et al. 2017) on the reference scene of MODEL.md s. 7\n\n"
              "usage: awj_jet [options]\n\n");
  jet::print_jet_flags(std::cout, jet::jet_parameters{});
  std::printf("  %-18s %-6s %s\n", "--launch", "homog.",
              "homogeneous (the paper's: every bead at v0 at the exit) or canon-flow (carried out of the tube by the "
              "water stream: --tube-length, --stream, --entry-speed)");
  std::printf("  %-18s %-6s %s\n", "--study", "paper", "the paper's parameter study: Cv = 0 at h = 0, 3 .. 10 mm; h = 10 mm at Cv = 1 .. 5 %");
  std::printf("  %-18s %-6s %s\n", "--out", "dir", "folder of every file written (default .)");
  std::printf("  %-18s %-6s %s\n", "--keep-runs", "", "a study keeps its finished runs in <out>/runs/ after study.csv (default: removed then;");
  std::printf("  %-18s %-6s %s\n", "", "", "a study killed half-way resumes from them when run again with the same arguments)");
  std::printf("  %-18s %-6s %s\n", "--csv", "file", "write F(t) of a single run as t_s,F_N");
  std::printf("  %-18s %-6s %s\n", "--plots", "", "single run: rings.csv, force.csv and, with gnuplot, rings.png, force.png (a study always plots)");
  std::printf("  %-18s %-6s %s\n", "", "", "with --diagnostics: impact_*.csv, rings_t.csv (ring pressures against t) and their PNGs");
  std::printf("  %-18s %-6s %s\n", "--vtk", "prefix", "write the particles (<prefix>_NNNNNN.vtk) and the target pressure field (<prefix>_target_*.vtk) for ParaView");
  std::printf("  %-18s %-6s %s\n", "--vtk-every", "-", "steps between two VTK files (default 500)");
  std::printf("  %-18s %-6s %s\n", "--help", "", "this list");
}

void print_result_line(const jet::study_point& r) {
  std::printf("%s\n", jet::result_line(r).c_str());
  if (!r.impact.empty()) std::printf("%s\n", jet::impact_line(r.impact).c_str());
  std::fflush(stdout);
}

std::ofstream open_file(const std::filesystem::path& file) {
  std::ofstream out(file);
  moreau::require(bool(out), "awj_jet", "cannot write the file", file.string());
  return out;
}

// The program for the jet of `Config` (the paper's launch, or by the stream: --launch).
template <class Config>
int run_program(const jet::jet_parameters& p, const jet::point_options& point, bool study, bool plots,
                const std::filesystem::path& out_dir, std::string csv, const std::string& vtk_prefix, double vtk_every,
                int rank, int ranks) {
  (void)rank;
  try {
    p.validate();
    if (rank == 0)
      std::printf("parameters (MODEL.md s. 7 unless set): D = %.3f mm, beads U[%.3f, %.3f] mm, column %.1f mm, Cv %.2f %%, "
                "p = %.1f MPa -> v0 = %.2f m/s, h = %.2f mm, rho_air %.3f, C_d %.2f, mu %.2f/%.2f, theta %.2f, QM/16 %.3g, "
                "seed %llu\n",
                p.canon_diameter * 1e3, p.bead_diameter_min * 1e3, p.bead_diameter_max * 1e3, p.column_height * 1e3,
                100 * p.abrasive_volume_ratio, p.pressure * 1e-6, p.launch_velocity(), p.standoff * 1e3, p.air_density,
                p.drag_coefficient, p.abrasive_friction, p.water_friction, p.theta, p.tolerance,
                static_cast<unsigned long long>(p.seed));
    std::filesystem::create_directories(out_dir);
    const bool terminal = isatty(fileno(stderr)) != 0;

    if (study) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto points = jet::paper_study_points(p);
      const auto done = [&](const jet::study_point& r, std::size_t finished, std::size_t n) {
        print_result_line(r);
        if (terminal) std::fprintf(stderr, "[study %zu/%zu]\n", finished, n);
      };
#if defined(MOREAU_HAS_MPI)
      const auto results = ranks > 1 ? jet::run_study_mpi<Config>(points, point, done) : jet::run_study<Config>(points, point, done);
      if (rank != 0) return 0;
#else
      const auto results = jet::run_study<Config>(points, point, done);
#endif
      {
        std::ofstream out = open_file(out_dir / "study.csv");
        jet::write_study_csv(out, results);
      }
      if (point.fit == jet::footprint_fit::double_gaussian) {
        std::ofstream out = open_file(out_dir / "study_double_gaussian.csv");
        jet::write_double_gaussian_csv(out, results);
      }
      if (!results.empty() && results.front().exit) {
        std::ofstream out = open_file(out_dir / "study_exit.csv");
        jet::write_exit_csv(out, results);
      }
      if (point.erosion.model != jet::erosion_model::none) {
        std::ofstream out = open_file(out_dir / "study_erosion.csv");
        jet::write_erosion_study_csv(out, results);
      }
      for (const auto& r : results) {
        char name[64], title[96];
        std::snprintf(name, sizeof name, "rings_h%g_cv%g.csv", r.h_mm, r.cv_percent);
        {
          std::ofstream out = open_file(out_dir / name);
          jet::write_ring_profile_csv(out, r);
        }
        std::snprintf(title, sizeof title, "ring pressures, h = %g mm, Cv = %g %%, %zu seeds", r.h_mm, r.cv_percent,
                      r.runs.size());
        awj_plots::ring_profile(out_dir, name, title, r.double_fit.has_value());
      }
      awj_plots::study(out_dir);
      std::size_t stored = 0;
      for (const auto& r : results) stored += r.stored_runs;
      std::printf("study: %zu points x %d seeds on %d x %u jobs in %.1f s; wrote %s\n", points.size(), point.seeds,
                  ranks, point.jobs, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  (out_dir / "study.csv").string().c_str());
      if (!point.run_store.empty())
        std::printf("study: %zu of %zu runs taken from %s (finished before)\n", stored,
                    points.size() * std::size_t(point.seeds), point.run_store.string().c_str());
      return 0;
    }

    const auto progress = [&](double f) {
      if (terminal) std::fprintf(stderr, "\r[flight %3.0f %%]%s", 100 * f, f >= 1 ? "\n" : "");
    };
    const jet::study_point r =
        vtk_prefix.empty()
            ? jet::run_point<Config>(p, point, progress)
            : jet::run_point<Config>(p, point, progress,
                             moreau::io::vtk_writer({.prefix = (out_dir / vtk_prefix).string(),
                                                     .every_n_steps = static_cast<std::uint64_t>(vtk_every)}));
    const auto& e = r.ensemble;
    if (point.seeds == 1) {
      jet::write_run_details(std::cout, r.runs.front(), e.runs.front());
    } else {
      for (std::size_t k = 0; k < e.runs.size(); ++k)
        std::printf("seed %llu: F = %.3f N, rG = %.4f mm, Pmax = %.2f MPa, correlation %.2f %%\n",
                    static_cast<unsigned long long>(p.seed + k), e.runs[k].profile.mean_force,
                    e.runs[k].fit.gaussian_radius * 1e3, e.runs[k].fit.peak_pressure * 1e-6,
                    e.runs[k].fit.correlation_percent);
      std::printf("per seed (mean, sd): F = %.3f, %.3f N; rG = %.4f, %.4f mm; Pmax = %.2f, %.2f MPa\n",
                  e.force.mean, e.force.standard_deviation, e.gaussian_radius.mean * 1e3,
                  e.gaussian_radius.standard_deviation * 1e3, e.peak_pressure.mean * 1e-6,
                  e.peak_pressure.standard_deviation * 1e-6);
      std::printf("ensemble of %d, seed-averaged rings fitted: F = %.3f +- %.3f N, rG = %.4f +- %.4f mm, Pmax = %.2f "
                  "+- %.2f MPa, correlation %.2f %% (+- standard errors)\n",
                  point.seeds, e.pooled.profile.mean_force, e.pooled.force_standard_error,
                  e.pooled.fit.gaussian_radius * 1e3, e.pooled.gaussian_radius_standard_error * 1e3,
                  e.pooled.fit.peak_pressure * 1e-6, e.pooled.peak_pressure_standard_error * 1e-6,
                  e.pooled.fit.correlation_percent);
    }
    print_result_line(r);
    if (point.diagnostics) {
      {  // closed before gnuplot reads them
        std::ofstream history = open_file(out_dir / "impact_history.csv"),
                      profiles = open_file(out_dir / "impact_profiles.csv");
        r.diagnostics.front().write_history_csv(history);
        jet::impact_diagnostics::write_profiles_csv(profiles, r.impact.front());
        for (std::size_t k = 0; k < r.runs.size(); ++k) {
          std::ofstream rings = open_file(out_dir / (k == 0 ? std::string("rings_t.csv")
                                                            : "rings_t_seed" + std::to_string(p.seed + k) + ".csv"));
          jet::write_ring_history_csv(rings, r.runs[k], 0.5e-6);
        }
      }
      awj_plots::impact(out_dir);
      std::printf("diagnostics: wrote impact_history.csv, impact_profiles.csv, rings_t.csv (first seed)%s\n",
                  r.runs.size() > 1 ? " and rings_t_seed<N>.csv (the others)" : "");
    }
    if (r.exit) {
      std::ofstream out = open_file(out_dir / "exit.csv");
      jet::write_exit_rings_csv(out, *r.exit);
      std::printf("canon flow: wrote exit.csv (the beads crossing the exit, ring by ring of the bore)\n");
    }
    if (r.erosion) {
      {  // closed before gnuplot reads them
        std::ofstream rates = open_file(out_dir / "erosion.csv");
        jet::write_erosion_csv(rates, *r.erosion);
        if (r.erosion->traverse_speed > 0) {
          std::ofstream kerf = open_file(out_dir / "kerf.csv");
          jet::write_kerf_csv(kerf, *r.erosion);
        }
      }
      jet::write_erosion_surface_vtk((out_dir / "erosion_target.vtk").string(), *r.erosion, p.standoff);
      awj_plots::erosion(out_dir, *r.erosion);
      std::printf("erosion: wrote erosion.csv%s, erosion_target.vtk (the eroded target after %g s) and their PNGs\n",
                  r.erosion->traverse_speed > 0 ? ", kerf.csv" : "", r.erosion->exposure_time);
    }
    if (plots && csv.empty()) csv = "force.csv";
    if (!csv.empty()) {
      std::ofstream out = open_file(out_dir / csv);
      jet::write_force_csv(out, r.runs.front());
    }
    if (plots) {
      {
        std::ofstream out = open_file(out_dir / "rings.csv");
        jet::write_ring_profile_csv(out, r);
      }
      char title[96];
      std::snprintf(title, sizeof title, "ring pressures, h = %g mm, Cv = %g %%", r.h_mm, r.cv_percent);
      awj_plots::ring_profile(out_dir, "rings.csv", title, r.double_fit.has_value());
      const auto& window = e.runs.front().profile;
      awj_plots::force_history(out_dir, csv, window.window_begin, window.window_end, window.mean_force);
    }
    if (!vtk_prefix.empty()) {
      const auto files = jet::write_target_field_vtk((out_dir / vtk_prefix).string(),
                                                     static_cast<std::uint64_t>(vtk_every), r.runs.front(),
                                                     e.runs.front());
      std::printf("vtk: wrote %llu target pressure files %s_target_*.vtk beside the particle files\n",
                  static_cast<unsigned long long>(files), (out_dir / vtk_prefix).string().c_str());
    }
    return 0;
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "awj_jet: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
#if defined(MOREAU_HAS_MPI)
  const jet::mpi_session mpi(argc, argv);
  const int rank = mpi.rank(), ranks = mpi.size();
#else
  const int rank = 0, ranks = 1;
#endif
  jet::jet_parameters p;
  jet::point_options point{.jobs = std::max(1u, std::thread::hardware_concurrency())};
  bool study = false, plots = false, keep_runs = false;
  std::filesystem::path out_dir = ".";
  std::string csv, vtk_prefix, launch = "homogeneous";
  double vtk_every = 500;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--help" || flag == "-h") {
        print_help();
        return 0;
      }
      if (jet::read_jet_flag(argc, argv, i, p, point)) continue;
      if (flag == "--out") out_dir = jet::flag_value(argc, argv, i);
      else if (flag == "--csv") csv = jet::flag_value(argc, argv, i);
      else if (flag == "--plots") plots = true;
      else if (flag == "--keep-runs") keep_runs = true;
      else if (flag == "--vtk") vtk_prefix = jet::flag_value(argc, argv, i);
      else if (flag == "--vtk-every") vtk_every = jet::read_number(flag, jet::flag_value(argc, argv, i), 1, 1e9);
      else if (flag == "--launch") {
        launch = jet::flag_value(argc, argv, i);
        if (launch != "homogeneous" && launch != "canon-flow")
          fail("--launch: '" + launch + "' is not a known launch (accepted: homogeneous, canon-flow)");
      } else if (flag == "--study") {
        const std::string what = jet::flag_value(argc, argv, i);
        if (what != "paper") fail("--study: '" + what + "' is not a known study (accepted: paper)");
        study = true;
      } else fail("unknown option '" + flag + "'");
    }
  } catch (const jet::command_line_error& e) {
    fail(e.what());
  }
  if (ranks > 1 && !study)
    fail("only --study spreads its runs over MPI ranks; run one point in one process (ranks " +
         std::to_string(ranks) + ")");
  // A study keeps each finished run in <out>/runs/ until study.csv is written: a study killed
  // half-way and run again with the same arguments flies only what was not finished.
  if (study && ranks == 1 && !point.diagnostics) point.run_store = out_dir / "runs";
  const int code =
      launch == "canon-flow"
          ? run_program<jet::canon_flow_jet_config>(p, point, study, plots, out_dir, csv, vtk_prefix, vtk_every, rank,
                                                   ranks)
          : run_program<jet::jet_config>(p, point, study, plots, out_dir, csv, vtk_prefix, vtk_every, rank, ranks);
  if (code == 0 && !point.run_store.empty() && !keep_runs) std::filesystem::remove_all(point.run_store);
  return code;
}