// SPDX-License-Identifier: MIT
// Scene B of ../shared/scenes/README.md, shared with YADE and LIGGGHTS: a dense column of 5000
// spheres (φ ≈ 0.53, ρ = 2500 kg/m³, μ = 0.3, e = 0.5) leaves a tube of radius R_c = 0.5 mm at
// z = 5 mm at (0, 0, −v0), no gravity, and hits an infinite plane at z = 0. The steady force
// on the plane is the momentum flux F_ref = ρ φ π R_c² v0²; it is averaged over
// t_hit + t_col/4 ≤ t ≤ t_hit + 3t_col/4 (t_hit = 5 mm/v0, t_col = h_col/v0); t_end = 1.25 (5 mm + h_col)/v0.
//   --model nscd: Signorini–Coulomb with Newton restitution, Moreau–Jean θ = 1/2, NLGS (QM/16);
//   --model hertz_mindlin: Hertz–Mindlin (E = 7e10 Pa, ν = 0.3) + velocity Verlet at 0.1 × Rayleigh.
// Stable: no error (NaN, step guard, energy monitor), KE never above KE(0), no centre below
// the plane. Spheres with |x| > 5 mm, |y| > 5 mm or z < −5 mm are removed (checked every 20
// steps, at the end of each force window).
// Options: --model, --v0 [m/s], --dt [s], --file, --csv <file> (t_s,F_N over 20-step windows),
// --sweep (v0 = 600 m/s, Δt = 1, 2, 4, 8, 16 × 5.17e-9 s, both models unless --model is given),
// --tolerance, --sweeps-per-check, --max-checks, --max-wall [s], --skin (Verlet list, × r_max).
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "scene_support.hpp"

namespace {

using namespace moreau;

using bench::hertz_mindlin_config;
using bench::nscd_config;

constexpr double density = bench::scene_density;
constexpr double friction = bench::scene_friction;
constexpr double restitution = bench::scene_restitution;
constexpr double young_modulus = 7e10; // glass, the scene's E for compliant codes [Pa]
constexpr double poisson_ratio = 0.3;  // [-]
constexpr double outflow_half_width = 5e-3;  // |x|, |y| beyond this are removed [m]
constexpr double outflow_depth = -5e-3;      // z below this is removed [m]
constexpr int window_steps = 20;             // force averaging window [steps]
constexpr double sweep_base_step = 5.17e-9;  // the 0.1 × Rayleigh reference step [s]

struct scene_geometry {
  double exit_height;  // tube exit = gap to the plane [m]
  double column_height;
  double tube_top;
  double tube_radius;
  double solid_fraction;  // of the column, from the file [-]
  double r_min;
  double r_max;
};

struct run_settings {
  double v0;
  double dt;
  double max_wall = 0;
  std::string csv;
  // Verlet-list skin in units of r_max. The column moves as a block (no rebuild) but the
  // splash moves ~v0Δt ≈ r_min/4 per step relative to it, so a skin of 2 r_max keeps a list
  // for ~10 steps there: 5.3 → 3.6 s CPU at 600 m/s against 0.3 r_max (README).
  double skin_factor = 2.0;
};

struct jet_result {
  std::uint64_t steps = 0;
  double wall = 0, cpu = 0;
  double peak_force = 0, mean_force = 0, reference_force = 0;
  double max_ke_ratio = 0, min_z = std::numeric_limits<double>::infinity();
  bool stable = true;
  std::string why;  // what made a run unstable or cut it
  run_totals totals{};
  std::size_t removed = 0;
  std::uint64_t list_builds = 0;  // Verlet-list builds of the broad phase [-]
  double tube_off_time = -1;  // when the tube was switched off, −1 = never [s]
};

scene_geometry geometry_of(const bench::sphere_file& file) {
  scene_geometry g{file.at("gap"), file.at("h_col"), file.at("tube_top"), file.at("cyl_radius"), 0,
                   std::numeric_limits<double>::infinity(), 0};
  double solid = 0;
  for (const auto& s : file.spheres) {
    solid += 4.0 / 3.0 * math::pi<double> * s.radius * s.radius * s.radius;
    g.r_min = std::min(g.r_min, s.radius);
    g.r_max = std::max(g.r_max, s.radius);
  }
  g.solid_fraction = solid / (math::pi<double> * g.tube_radius * g.tube_radius * g.column_height);
  return g;
}

struct walls {
  wall_handle target;
  wall_handle tube;
};

template <class World> walls build(World& w, const bench::sphere_file& file, const scene_geometry& g, double v0) {
  const std::uint32_t glass = w.add_material({.density = density});
  const wall_handle target = w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, glass);
  const wall_handle tube = w.add(boundaries::cylinder<double>{.origin = {0, 0, g.exit_height},
                                     .axis = {0, 0, 1},
                                     .radius = g.tube_radius,
                                     .length = g.tube_top - g.exit_height},
        glass);
  for (const auto& s : file.spheres)
    w.add_body({s.radius}, {.position = {s.x, s.y, s.z}, .velocity = {0, 0, -v0}, .material = glass});
  return {target, tube};
}

template <class World>
jet_result run(World& w, wall_handle target, wall_handle tube, const scene_geometry& g, const run_settings& settings) {
  jet_result r;
  bool tube_on = true;
  // Lowest centre height from which a sphere outside the tube could reach its extent within a
  // step: a diameter plus twice the launch speed times the step below the exit [m].
  const double tube_guard_height = g.exit_height - 2 * g.r_max - 2 * settings.v0 * settings.dt;
  const double t_hit = g.exit_height / settings.v0, t_col = g.column_height / settings.v0;
  const double t_end = 1.25 * (g.exit_height + g.column_height) / settings.v0;
  const double mean_from = t_hit + 0.25 * t_col, mean_to = t_hit + 0.75 * t_col;
  r.reference_force = density * g.solid_fraction * math::pi<double> * g.tube_radius * g.tube_radius * settings.v0 * settings.v0;
  const double ke0 = w.kinetic_energy();
  std::vector<std::pair<double, double>> series;
  double window_force = 0, window_time = 0, mean_impulse = 0, mean_time = 0;
  int in_window = 0;
  const auto outside = [&](std::size_t i) {
    const auto& x = w.bodies().position[i];
    return std::abs(x.x()) > outflow_half_width || std::abs(x.y()) > outflow_half_width || x.z() < outflow_depth;
  };

  const bench::loop_clock clock;
  while (w.time() < t_end * (1 - 1e-12)) {
    try {
      r.totals.add(w.step(settings.dt));
    } catch (const moreau::error& e) {  // non-finite state, step guard or energy monitor
      r.stable = false;
      r.why = e.what();
      break;
    }
    const double f = w.wall_reaction(target).z();
    const double t_mid = w.time() - 0.5 * settings.dt;
    window_force += f;
    window_time += t_mid;
    if (t_mid >= mean_from && t_mid <= mean_to) {
      mean_impulse += f * settings.dt;
      mean_time += settings.dt;
    }
    const double ke = w.kinetic_energy();
    r.max_ke_ratio = std::max(r.max_ke_ratio, ke / ke0);
    if (!(ke <= ke0 * (1 + 1e-9))) {
      r.stable = false;
      r.why = "kinetic energy above its initial value";
    }
    const auto& b = w.bodies();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const auto& x = b.position[i];
      r.min_z = std::min(r.min_z, double(x.z()));
      // Workaround (reported): boundaries::cylinder has its free side inside only, so a sphere that
      // comes back up *outside* the open tube (ρ > R_c) and reaches its axial extent gets a gap
      // of −(ρ − R_c) ~ −mm and is thrown or trapped. The column moves rigidly at v0 inside the
      // tube and never touches it, so the tube is switched off before any sphere can get there.
      if (tube_on && x.z() > tube_guard_height && x.x() * x.x() + x.y() * x.y() > g.tube_radius * g.tube_radius) {
        w.set_wall_enabled(tube, false);
        tube_on = false;
        r.tube_off_time = w.time();
      }
    }
    if (++in_window == window_steps) {
      series.emplace_back(window_time / window_steps, window_force / window_steps);
      r.peak_force = std::max(r.peak_force, window_force / window_steps);
      window_force = window_time = 0;
      in_window = 0;
      r.removed += w.remove_bodies_if_not([&](std::size_t i) { return !outside(i); });
      if (settings.max_wall > 0 && clock.wall_seconds() > settings.max_wall) {
        r.why = "cut by --max-wall at t = " + std::to_string(w.time()) + " s";
        break;
      }
    }
  }
  r.wall = clock.wall_seconds();
  r.cpu = clock.cpu_seconds();
  r.steps = w.step_count();
  r.list_builds = w.broad_phase().builds();
  r.mean_force = mean_time > 0 ? mean_impulse / mean_time : 0.0;
  if (r.min_z < 0 && r.stable) {
    r.stable = false;
    r.why = "a sphere centre went below the plane";
  }
  if (!settings.csv.empty()) {
    std::ofstream out(settings.csv);
    if (!out) throw std::runtime_error("cannot write " + settings.csv);
    out << "t_s,F_N\n";
    out.precision(9);
    for (const auto& [t, force] : series) out << t << ',' << force << '\n';
  }
  return r;
}

void print(const char* model, const run_settings& s, const jet_result& r, std::size_t n) {
  std::printf("scene=jet_impact model=%s v0=%g dt=%.4g steps=%llu wall_s=%.3f cpu_s=%.3f peak_force_n=%.5g "
              "mean_force_n=%.5g reference_force_n=%.5g max_ke_ratio=%.6f min_z_m=%.4g stable=%s\n",
              model, s.v0, s.dt, static_cast<unsigned long long>(r.steps), r.wall, r.cpu, r.peak_force, r.mean_force,
              r.reference_force, r.max_ke_ratio, r.min_z, r.stable ? "yes" : "no");
  std::fflush(stdout);
  const auto& t = r.totals;
  const double phases = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
  std::fprintf(stderr,
               "# mean_over_reference=%.4f cpu_us_per_particle_step=%.4g (N = %zu at the start) mean_contacts=%.0f "
               "mean_sweeps=%.2f unconverged_steps=%llu max_solver_error=%.3g max_interpenetration=%.4g removed=%zu "
               "detection_share=%.3f solve_share=%.3f list_builds=%llu tube_off_s=%.4g%s%s\n",
               r.reference_force > 0 ? r.mean_force / r.reference_force : 0.0,
               1e6 * r.cpu / (double(std::max<std::uint64_t>(r.steps, 1)) * double(n)), n,
               t.steps ? double(t.contact_steps) / double(t.steps) : 0.0,
               t.steps ? double(t.iterations) / double(t.steps) : 0.0,
               static_cast<unsigned long long>(t.unconverged_steps), t.max_solver_error, t.max_interpenetration,
               r.removed, phases > 0 ? t.detection_seconds / phases : 0.0, phases > 0 ? t.solve_seconds / phases : 0.0,
               static_cast<unsigned long long>(r.list_builds), r.tube_off_time, r.why.empty() ? "" : " note: ", r.why.c_str());
}

struct solver_settings {
  double tolerance;
  int sweeps_per_check;
  int max_checks;
};

/// One run; `sweep` lets a step go above the critical one (warn) and raises the step guard so
/// that the sweep shows stability, not a refusal.
void run_model(const std::string& model, const bench::sphere_file& file, const scene_geometry& g, run_settings s,
               bool has_dt, const solver_settings& solver, bool sweep) {
  const double displacement_ratio = sweep ? 2.0 : 0.5;
  if (model == "nscd") {
    // Δt = r_min/(4 v0): a sphere at the launch speed moves a quarter of the smallest radius
    // per step (2.06e-8 s at 600 m/s, ≈ 4 × the compliant step). The 600 m/s sweep puts the
    // mean force within 2–3.4 % of the momentum flux at every Δt from 1 to 16 × 5.17e-9 s
    // (benchmarks/README.md), so the step is set by resolving the motion, not by the force.
    if (!has_dt) s.dt = 0.25 * g.r_min / s.v0;
    world<nscd_config> w{{.gravity = {0, 0, 0},
                          .contact_law = {.friction = friction, .restitution = restitution, .form = contact::impact::newton},
                          .integrator = {.theta = 0.5, .max_displacement_ratio = displacement_ratio},
                          .solver = {.tolerance = solver.tolerance,
                                     .sweeps_per_check = solver.sweeps_per_check,
                                     .max_checks = solver.max_checks},
                          .broad_phase = {.skin_factor = s.skin_factor}}};
    const walls wall = build(w, file, g, s.v0);
    print("nscd", s, run(w, wall.target, wall.tube, g, s), file.spheres.size());
  } else if (model == "hertz_mindlin") {
    const contact::hertz_mindlin::parameters law{
        .young_modulus = young_modulus, .poisson_ratio = poisson_ratio, .friction = friction, .restitution = restitution};
    if (!has_dt) s.dt = 0.1 * contact::hertz_mindlin::critical_time_step(law, 0.0, g.r_min, density);
    world<hertz_mindlin_config> w{
        {.gravity = {0, 0, 0},
         .contact_law = law,
         .integrator = {.above_critical = sweep ? integrators::on_critical_step::warn : integrators::on_critical_step::refuse,
                        .max_displacement_ratio = displacement_ratio},
         .broad_phase = {.skin_factor = s.skin_factor}}};
    const walls wall = build(w, file, g, s.v0);
    print("hertz_mindlin", s, run(w, wall.target, wall.tube, g, s), file.spheres.size());
  } else {
    throw std::runtime_error("--model must be nscd or hertz_mindlin, got '" + model + "'");
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const bench::options opt(argc, argv);
  opt.only({"model", "v0", "dt", "file", "csv", "sweep", "tolerance", "sweeps-per-check", "max-checks", "max-wall",
            "threads", "skin"});
  if (opt.number("threads", 1) != 1) throw std::runtime_error("--threads: this engine steps on one thread");
  const auto file = bench::read_sphere_file(opt.text("file", (bench::scenes_folder() / "jet_column_5000.txt").string()));
  const scene_geometry g = geometry_of(file);
  const solver_settings solver{opt.number("tolerance", 1e-4), int(opt.number("sweeps-per-check", 10)),
                               int(opt.number("max-checks", 100))};
  run_settings s{opt.number("v0", 100), opt.number("dt", 0), opt.number("max-wall", 0), opt.text("csv", ""),
                 opt.number("skin", 2.0)};
  if (!(s.skin_factor >= 0)) throw std::runtime_error("--skin must be >= 0 (units of the largest radius)");
  if (!(s.v0 > 0)) throw std::runtime_error("--v0 must be > 0");
  if (opt.has("sweep")) {
    std::vector<std::string> models{"nscd", "hertz_mindlin"};
    if (opt.has("model")) models = {opt.text("model", "")};
    s.v0 = 600;
    s.csv.clear();
    for (const auto& model : models)
      for (const int k : {1, 2, 4, 8, 16}) {
        s.dt = k * sweep_base_step;
        run_model(model, file, g, s, true, solver, true);
      }
    return 0;
  }
  run_model(opt.text("model", "nscd"), file, g, s, opt.has("dt"), solver, false);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "jet_impact: %s\n", e.what());
  return 1;
}
