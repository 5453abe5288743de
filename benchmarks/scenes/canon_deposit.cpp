// SPDX-License-Identifier: MIT
// Scene A of ../shared/scenes/README.md, shared with YADE and LIGGGHTS: 5000 spheres (ρ = 2500
// kg/m³, r ∈ [50, 100] µm, solid fraction 0.30) fall from rest under gravity into a tube of
// radius R_c = 0.5 mm on a floor at z = 0, μ = 0.3, e = 0.5, until the kinetic energy (with
// rotation) falls below 1e-6 of its running maximum (checked after 2 ms, cap 0.3 s).
//   --model nscd: Signorini–Coulomb with Newton restitution (bounce threshold, overlap
//     recovery), Moreau–Jean θ = 1/2 with an adaptive step, NLGS (QM/16, projected SOR);
//   --model hertz_mindlin: Hertz–Mindlin (E = 1e7 Pa, ν = 0.3, Tsuji damping from e) with
//     velocity Verlet at 0.1 × the Rayleigh time of the smallest sphere (≈ 4.33e-7 s).
// One result line on stdout (the format, plus stop=ke_rule|t_cap|time_cap|error), one
// `#` line of diagnostics on stderr (with the smallest and mean step). Options: --model,
// --dt [s] (nscd: the largest step), --courant (nscd: Δt ≤ courant · r_min / max |v|, 0 = fixed
// step), --recovery-speed, --bounce-speed [m/s], --file, --t-max [s], --max-wall, --max-cpu
// [s] (cut the run; 0 = no cap), --tolerance, --sweeps-per-check, --max-checks, --relaxation
// (NLGS, --model nscd), --trace k (a `# trace` line every k steps:
// time, KE over its maximum, largest speed, and the window's contacts, sweeps, unconverged
// steps, solver error and interpenetration).
#include <cstdio>
#include <exception>
#include <limits>
#include <string>

#include "scene_support.hpp"

namespace {

using namespace moreau;

using bench::hertz_mindlin_config;
using bench::nscd_config;

constexpr double density = bench::scene_density;
constexpr double friction = bench::scene_friction;
constexpr double restitution = bench::scene_restitution;
constexpr double young_modulus = 1e7;   // the scene's E for compliant codes [Pa]
constexpr double poisson_ratio = 0.3;   // [-]
constexpr double check_after = 2e-3;    // the stop rule is checked from this time on [s]
constexpr double energy_fraction = 1e-6;  // stop when KE < this × max KE [-]

struct run_settings {
  double dt;        // the step, or its largest value when `courant` > 0 [s]
  double courant;   // > 0: adaptive step Δt = min(dt, courant · r_min / max |v|) [-]
  double r_min;     // smallest radius [m]
  double t_max;
  double max_wall;  // cut the run after this wall time, 0 = no cap [s]
  double max_cpu;   // cut the run after this CPU time, 0 = no cap [s]
  int trace;        // print a `# trace` line every this many steps, 0 = none [-]
};

struct deposit_result {
  std::uint64_t steps = 0;
  double t_end = 0, wall = 0, cpu = 0;
  double h_bed = 0, phi_bottom = 0, max_overlap_over_rmean = 0, contacts_per_sphere = 0;
  const char* stop = "t_cap";
  // Diagnostics.
  run_totals totals{};
  double coordination = 0;  // 2 × loaded sphere–sphere contacts / N [-]
  double max_ke = 0;
  double min_dt = std::numeric_limits<double>::infinity();
};

template <class World> void build(World& w, const bench::sphere_file& file, double tube_radius, double tube_length) {
  const std::uint32_t glass = w.add_material({.density = density});
  w.add(boundaries::plane<double>{.point = {0, 0, 0}, .normal = {0, 0, 1}}, glass);
  w.add(boundaries::cylinder<double>{.origin = {0, 0, 0}, .axis = {0, 0, 1}, .radius = tube_radius, .length = tube_length},
        glass);
  for (const auto& s : file.spheres) w.add_body({s.radius}, {.position = {s.x, s.y, s.z}, .material = glass});
}

template <class World> double largest_speed(const World& w) {
  double v_max = 0;
  for (const auto& v : w.bodies().velocity) v_max = std::max(v_max, double(v.norm()));
  return v_max;
}

template <class World>
deposit_result run(World& w, const run_settings& settings, double tube_radius, double mean_radius) {
  deposit_result r;
  const std::size_t n = w.body_count();
  const bench::loop_clock clock;
  double max_ke = 0;
  double next_progress = 30;
  run_totals window{};  // the steps since the last trace line
  while (w.time() < settings.t_max * (1 - 1e-12)) {
    try {
      double dt = settings.dt;
      if (settings.courant > 0) {
        const double v_max = largest_speed(w);
        if (v_max > 0) dt = std::min(dt, settings.courant * settings.r_min / v_max);
      }
      r.min_dt = std::min(r.min_dt, dt);
      const step_report& step = w.step(dt);
      r.totals.add(step);
      window.add(step);
    } catch (const moreau::error& e) {  // step guard or energy monitor: report what was reached
      std::fprintf(stderr, "# step %llu refused: %s\n", static_cast<unsigned long long>(w.step_count()), e.what());
      r.stop = "error";
      break;
    }
    const double ke = w.kinetic_energy();
    max_ke = std::max(max_ke, ke);
    if (settings.trace > 0 && w.step_count() % std::uint64_t(settings.trace) == 0) {
      std::fprintf(stderr,
                   "# trace t=%.5g ke/max=%.3g v_max=%.3g contacts=%.0f sweeps=%.1f unconverged=%llu "
                   "max_error=%.3g max_interpenetration=%.3g cpu=%.1f\n",
                   w.time(), ke / max_ke, largest_speed(w), double(window.contact_steps) / double(window.steps),
                   double(window.iterations) / double(window.steps),
                   static_cast<unsigned long long>(window.unconverged_steps), window.max_solver_error,
                   window.max_interpenetration, clock.cpu_seconds());
      window = {};
    }
    if (w.time() >= check_after && ke < energy_fraction * max_ke) {
      r.stop = "ke_rule";
      break;
    }
    if (settings.max_wall > 0 || settings.max_cpu > 0 || (w.step_count() & 1023) == 0) {
      const double wall = clock.wall_seconds();
      if ((settings.max_wall > 0 && wall > settings.max_wall) ||
          (settings.max_cpu > 0 && clock.cpu_seconds() > settings.max_cpu)) {
        r.stop = "time_cap";
        break;
      }
      if (wall > next_progress) {
        std::fprintf(stderr, "# progress t=%.4g s steps=%llu ke/max=%.3g wall=%.0f s\n", w.time(),
                     static_cast<unsigned long long>(w.step_count()), ke / max_ke, wall);
        next_progress += 30;
      }
    }
  }
  r.wall = clock.wall_seconds();
  r.cpu = clock.cpu_seconds();
  r.steps = w.step_count();
  r.t_end = w.time();
  r.max_ke = max_ke;

  const auto& b = w.bodies();
  for (std::size_t i = 0; i < n; ++i) r.h_bed = std::max(r.h_bed, b.position[i].z() + b.shape[i].radius);
  double solid = 0;
  for (std::size_t i = 0; i < n; ++i) solid += bench::sphere_volume_between(b.position[i].z(), b.shape[i].radius, 0, r.h_bed / 2);
  r.phi_bottom = solid / (math::pi<double> * tube_radius * tube_radius * r.h_bed / 2);
  r.max_overlap_over_rmean = bench::largest_overlap(b, tube_radius) / mean_radius;

  // Contacts carrying a compressive normal impulse (NSCD) or force (compliant) in the last step.
  std::size_t pairs = 0, walls = 0;
  const auto records = w.contacts();
  const auto infos = w.contact_infos();
  for (std::size_t k = 0; k < records.size(); ++k) {
    bool loaded;
    if constexpr (World::is_compliant)
      loaded = records[k].force.dot(records[k].normal) > 0;
    else
      loaded = records[k].impulse[0] > 0;
    if (!loaded) continue;
    if (infos[k].partner & World::wall_bit) ++walls; else ++pairs;
  }
  r.contacts_per_sphere = double(2 * pairs + walls) / double(n);
  r.coordination = double(2 * pairs) / double(n);
  return r;
}

void print(const char* model, std::size_t n, double dt, const deposit_result& r) {
  std::printf("scene=canon_deposit model=%s n=%zu dt=%.4g steps=%llu t_end_s=%.6g wall_s=%.3f cpu_s=%.3f h_bed_m=%.6g "
              "phi_bottom=%.4f max_overlap_over_rmean=%.4g contacts_per_sphere=%.3f stop=%s\n",
              model, n, dt, static_cast<unsigned long long>(r.steps), r.t_end, r.wall, r.cpu, r.h_bed, r.phi_bottom,
              r.max_overlap_over_rmean, r.contacts_per_sphere, r.stop);
  std::fflush(stdout);
  const auto& t = r.totals;
  const double phases = t.detection_seconds + t.free_velocity_seconds + t.solve_seconds + t.update_seconds;
  std::fprintf(stderr,
               "# cpu_us_per_particle_step=%.4g mean_contacts=%.0f mean_sweeps=%.2f unconverged_steps=%llu "
               "max_solver_error=%.3g max_interpenetration_run=%.4g coordination=%.3f detection_share=%.3f "
               "solve_share=%.3f max_ke_j=%.4g dt_min=%.4g dt_mean=%.4g\n",
               1e6 * r.cpu / (double(r.steps) * double(n)), t.steps ? double(t.contact_steps) / double(t.steps) : 0.0,
               t.steps ? double(t.iterations) / double(t.steps) : 0.0, static_cast<unsigned long long>(t.unconverged_steps),
               t.max_solver_error, t.max_interpenetration, r.coordination, phases > 0 ? t.detection_seconds / phases : 0.0,
               phases > 0 ? t.solve_seconds / phases : 0.0, r.max_ke, r.min_dt, r.t_end / double(std::max<std::uint64_t>(r.steps, 1)));
}

}  // namespace

int main(int argc, char** argv) try {
  const bench::options opt(argc, argv);
  opt.only({"model", "dt", "file", "t-max", "max-wall", "max-cpu", "tolerance", "sweeps-per-check", "max-checks", "relaxation", "threads", "trace", "courant", "recovery-speed", "bounce-speed"});
  if (opt.number("threads", 1) != 1) throw std::runtime_error("--threads: this engine steps on one thread");
  const std::string model = opt.text("model", "nscd");
  const auto file = bench::read_sphere_file(opt.text("file", (bench::scenes_folder() / "loose_cloud_5000.txt").string()));
  const double tube_radius = file.at("cyl_radius");
  const double tube_length = 1.05 * file.at("cloud_height");  // open at the top, 5 % taller than the cloud
  double r_min = std::numeric_limits<double>::infinity(), r_sum = 0;
  for (const auto& s : file.spheres) {
    r_min = std::min(r_min, s.radius);
    r_sum += s.radius;
  }
  const double mean_radius = r_sum / double(file.spheres.size());
  run_settings settings{.dt = 0,
                        .courant = 0,
                        .r_min = r_min,
                        .t_max = opt.number("t-max", 0.3),
                        .max_wall = opt.number("max-wall", 0),
                        .max_cpu = opt.number("max-cpu", 0),
                        .trace = int(opt.number("trace", 0))};

  if (model == "nscd") {
    // Adaptive step Δt = min(1e-4 s, 0.45 r_min / max |v|): a sphere moves at most 0.45 of
    // the smallest radius per step (the step guard refuses 0.5). The collapse runs at
    // 3e-5–1e-4 s, the bed at rest at 1e-4 s. A larger cap (2e-4, 4e-4 s) never meets the KE
    // rule by t = 0.3 s (KE/max stays near 1e-5) and leaves 1.6–5 % overlaps; a cap of 5e-5 s
    // meets it at t = 0.122 s in 48 s (benchmarks/README.md).
    settings.dt = opt.number("dt", 1e-4);
    settings.courant = opt.number("courant", 0.45);
    // Newton's law with e = 0.5 (the scene's), and two of its impact settings (impact.hpp):
    // * bounce threshold 0.05 m/s: slower approaches are inelastic. Without it every closed
    //   contact of the bed at rest is asked to bounce whatever its speed and the bed never
    //   settles (KE/max stalled at 2e-5, 45 % of the steps at the sweep cap);
    // * overlap recovery at 1e-3 m/s: Moreau–Jean never pushes an overlap out, and at
    //   these steps an impact lets in up to (1 − e/2)|u_n|Δt (30 % of r_min at the worst);
    //   at 1e-3 m/s a 1 µm overlap goes in ~20 steps of 1e-4 s, adding ½ m v_rec² at most.
    // NLGS (projected SOR, ω = 1.6): QM/16 at 1e-2, a check after 1 sweep then every 10, at
    // most 191 sweeps. At 2e-2 the KE rule is never met (KE/max ≈ 1e-5 at t = 0.3 s).
    world<nscd_config> w{{.gravity = {0, 0, -9.81},
                          .contact_law = {.friction = friction, .restitution = restitution, .form = contact::impact::newton,
                                          .recovery_speed = opt.number("recovery-speed", 1e-3),
                                          .bounce_speed = opt.number("bounce-speed", 0.05)},
                          .integrator = {.theta = 0.5},
                          .solver = {.tolerance = opt.number("tolerance", 1e-2),
                                     .sweeps_per_check = int(opt.number("sweeps-per-check", 10)),
                                     .max_checks = int(opt.number("max-checks", 20)),
                                     .relaxation = opt.number("relaxation", 1.6)}}};
    build(w, file, tube_radius, tube_length);
    print("nscd", w.body_count(), settings.dt, run(w, settings, tube_radius, mean_radius));
  } else if (model == "hertz_mindlin") {
    const contact::hertz_mindlin::parameters law{
        .young_modulus = young_modulus, .poisson_ratio = poisson_ratio, .friction = friction, .restitution = restitution};
    const double rayleigh = contact::hertz_mindlin::critical_time_step(law, 0.0, r_min, density);
    settings.dt = opt.number("dt", 0.1 * rayleigh);
    world<hertz_mindlin_config> w{{.gravity = {0, 0, -9.81}, .contact_law = law}};
    build(w, file, tube_radius, tube_length);
    print("hertz_mindlin", w.body_count(), settings.dt, run(w, settings, tube_radius, mean_radius));
  } else {
    throw std::runtime_error("--model must be nscd or hertz_mindlin, got '" + model + "'");
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "canon_deposit: %s\n", e.what());
  return 1;
}
