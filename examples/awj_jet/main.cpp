// SPDX-License-Identifier: MIT
// The flagship program: the abrasive water-jet model of Laniel et al. (2017) on the reference
// scene of MODEL.md §7 — a few hundred beads deposited and settled in the 0.76 mm canon,
// launched at v0 = 0.98 sqrt(2p/ρ_w), slowed by air past the exit, hitting the target at
// stand-off h; then the pressure footprint: plateau window, ring pressures, Gaussian fit with F
// forced (ring 0 out), correlation, eq. 5 and its mass-conservation variant. Every number used
// is printed, and what the run cost beside how accurate it was.
//
//   awj_jet [--h MM] [--cv PERCENT] [--pressure MPA | --v0 M_PER_S] [--seed N] [--seeds N]
//           [--column MM] [--dt S] [--csv FILE] [--study]
//   --seeds N  runs an ensemble of N seeds (seed, seed+1, …): mean and spread of F, rG, Pmax
//   --study    the paper's parameter study: Cv = 0 at h = 0, 3 … 10 mm, then h = 10 mm with
//              Cv = 1 … 5 % (18 runs; several minutes)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <moreau/jet.hpp>

namespace {

[[noreturn]] void usage(const char* message) {
  std::fprintf(stderr,
               "awj_jet: %s\nusage: awj_jet [--h MM] [--cv PERCENT] [--pressure MPA | --v0 M_PER_S] [--seed N] "
               "[--seeds N] [--column MM] [--dt S] [--csv FILE] [--study]\n",
               message);
  std::exit(2);
}

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    const std::string m = std::string("the value of ") + flag + " is not a number: '" + text + "'";
    usage(m.c_str());
  }
  return v;
}

void print_parameters(const moreau::jet::jet_parameters& p) {
  std::printf("parameters (MODEL.md section 7 unless set):\n");
  std::printf("  canon diameter %.3f mm; beads uniform by number in [%.3f, %.3f] mm; column %.1f mm\n",
              p.canon_diameter * 1e3, p.bead_diameter_min * 1e3, p.bead_diameter_max * 1e3, p.column_height * 1e3);
  std::printf("  Cv %.2f %%; garnet %.0f kg/m3; water %.0f kg/m3\n", 100 * p.abrasive_volume_ratio, p.abrasive_density,
              p.water_density);
  std::printf("  launch: p = %.1f MPa, C_vel = %.2f -> v0 = %.2f m/s\n", p.pressure * 1e-6, p.velocity_coefficient,
              p.launch_velocity());
  std::printf("  air: rho %.3f kg/m3, C_d %.2f; stand-off h = %.2f mm; friction %.2f (abrasive) / %.2f (water)\n",
              p.air_density, p.drag_coefficient, p.standoff * 1e3, p.abrasive_friction, p.water_friction);
  std::printf("  NSCD: Moreau-Jean theta %.2f, NLGS QM/16 tol %.3g, %d sweeps/check, %d checks max, IQS e = 0\n",
              p.theta, p.tolerance, p.sweeps_per_check, p.max_checks);
  std::printf("  rings %.2f mm out to %.1f mm, ring 0 excluded from the fit; seed %llu\n", p.rings.ring_width * 1e3,
              p.rings.max_radius * 1e3, static_cast<unsigned long long>(p.seed));
}

void print_line(const moreau::jet::jet_run& run, const moreau::jet::jet_result& r) {
  std::printf("awj: h_mm=%.2f cv_pct=%.2f v0=%.2f beads=%zu dt=%.3g F_N=%.3f rG_mm=%.4f Pmax_MPa=%.2f "
              "corr_pct=%.2f R2=%.4f F_eq5_N=%.3f F_mass_cons_N=%.3f momentum_balance=%.3f window_us=[%.3f,%.3f] "
              "wall_s=%.2f\n",
              run.parameters.standoff * 1e3, 100 * run.sample.phases.achieved_volume_ratio, run.exit_velocity,
              run.sample.beads, run.time_step, r.profile.mean_force, r.fit.gaussian_radius * 1e3,
              r.fit.peak_pressure * 1e-6, r.fit.correlation_percent, r.fit.r_squared, r.force_eq5,
              r.force_mass_conservation, r.momentum_balance, r.profile.window_begin * 1e6, r.profile.window_end * 1e6,
              run.deposit_seconds + run.settle_seconds + run.flight_seconds);
  std::fflush(stdout);
}

void print_details(const moreau::jet::jet_run& run, const moreau::jet::jet_result& r) {
  const auto& s = run.sample;
  std::printf("sample: %zu beads (%zu dropped by the deposit); deposit phi %.3f; settled %s in %d steps; "
              "H_s = %.3f mm, V = %.4g mm3, phi = %.3f\n",
              s.beads, s.dropped, s.deposit_packing_fraction, s.settled ? "yes" : "no (step cap)", s.settle_steps,
              s.height * 1e3, s.volume * 1e9, s.packing_fraction);
  std::printf("phases: %zu abrasive beads, Cv achieved %.3f %%, water-bead density %.1f kg/m3 (eq. M), mixture %.1f "
              "kg/m3; KS distance %.3f (critical %.3f): granulometry %s\n",
              s.phases.abrasive_count, 100 * s.phases.achieved_volume_ratio, s.phases.water_bead_density,
              s.phases.mixture_density, s.phases.ks_distance, s.phases.ks_critical,
              s.phases.granulometry_matches() ? "matches" : "DIFFERS");
  std::printf("flight: v0 %.2f m/s, dt %.3g s (v0 dt = %.3g r_min), mean drag length %.3f m, %zu beads removed by "
              "the sinks\n",
              run.exit_velocity, run.time_step, run.parameters.displacement_fraction, s.mean_drag_length,
              run.beads_removed);
  std::printf("footprint: window [%.3f, %.3f] us (plateau level %.2f N), F = %.3f N (%.3f N inside 2 mm)\n",
              r.profile.window_begin * 1e6, r.profile.window_end * 1e6, r.window.level, r.profile.mean_force,
              r.profile.mean_force_in_rings);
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
  moreau::jet::jet_parameters p;
  int seeds = 1;
  bool study = false;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage((flag + " needs a value").c_str());
      return argv[++i];
    };
    if (flag == "--h") p.standoff = 1e-3 * number("--h", value());
    else if (flag == "--cv") p.abrasive_volume_ratio = 1e-2 * number("--cv", value());
    else if (flag == "--pressure") p.pressure = 1e6 * number("--pressure", value());
    else if (flag == "--v0") p.exit_velocity = number("--v0", value());
    else if (flag == "--column") p.column_height = 1e-3 * number("--column", value());
    else if (flag == "--dt") p.time_step = number("--dt", value());
    else if (flag == "--seed") p.seed = static_cast<std::uint64_t>(number("--seed", value()));
    else if (flag == "--seeds") seeds = static_cast<int>(number("--seeds", value()));
    else if (flag == "--csv") csv = value();
    else if (flag == "--study") study = true;
    else usage(("unknown option '" + flag + "'").c_str());
  }
  try {
    p.validate();
    moreau::require(seeds >= 1 && seeds <= 1000, "awj_jet", "--seeds must lie in [1, 1000]", seeds);
    print_parameters(p);
    if (study) {
      std::printf("parameter study (Laniel et al. 2017): pure water over h, then Cv at h = 10 mm\n");
      std::vector<std::pair<double, double>> points;
      for (const double h : {0.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0}) points.push_back({h, 0.0});
      for (const double cv : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}) points.push_back({10.0, cv});
      for (const auto& [h, cv] : points) {
        moreau::jet::jet_parameters q = p;
        q.standoff = 1e-3 * h;
        q.abrasive_volume_ratio = 1e-2 * cv;
        const auto run = moreau::jet::run_jet(q);
        print_line(run, moreau::jet::analyze(run));
      }
      return 0;
    }
    if (seeds > 1) {
      std::vector<std::uint64_t> list;
      for (int k = 0; k < seeds; ++k) list.push_back(p.seed + std::uint64_t(k));
      const auto e = moreau::jet::run_ensemble(p, list);
      for (std::size_t k = 0; k < e.runs.size(); ++k)
        std::printf("seed %llu: F = %.3f N, rG = %.4f mm, Pmax = %.2f MPa, corr %.2f %%\n",
                    static_cast<unsigned long long>(list[k]), e.runs[k].profile.mean_force,
                    e.runs[k].fit.gaussian_radius * 1e3, e.runs[k].fit.peak_pressure * 1e-6,
                    e.runs[k].fit.correlation_percent);
      std::printf("ensemble of %d: F = %.3f +- %.3f N, rG = %.4f +- %.4f mm, Pmax = %.2f +- %.2f MPa, corr %.2f +- "
                  "%.2f %%\n",
                  seeds, e.force.mean, e.force.standard_deviation, e.gaussian_radius.mean * 1e3,
                  e.gaussian_radius.standard_deviation * 1e3, e.peak_pressure.mean * 1e-6,
                  e.peak_pressure.standard_deviation * 1e-6, e.correlation_percent.mean,
                  e.correlation_percent.standard_deviation);
      return 0;
    }
    const auto run = moreau::jet::run_jet(p);
    const auto result = moreau::jet::analyze(run);
    print_details(run, result);
    print_line(run, result);
    if (!csv.empty()) {
      std::ofstream out(csv);
      moreau::require(bool(out), "awj_jet", "cannot write the CSV file", csv);
      out << "t_s,F_N\n";
      for (std::size_t k = 0; k < run.sensor->step_count(); ++k)
        out << run.sensor->times()[k] << ',' << run.sensor->forces()[k] << '\n';
    }
    return 0;
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
