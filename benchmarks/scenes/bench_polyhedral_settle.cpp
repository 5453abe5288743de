// SPDX-License-Identifier: MIT
// The settling stage of examples/polyhedral_abrasive alone (issue #28: ≤ 15 s with φ within
// 0.01): the jet's sample at h = 10 mm, Cv = 5 %, drawn, deposited (grains as their bounding
// spheres) and settled on the floor as run_jet<Config> does (jet::settle's loop, with the step
// reports kept). One line per seed: bench=polyhedral_settle solver=… seed=… bodies=… grains=…
// steps=… settled=… seconds=… phi=… height_mm=… sweeps_per_step=… capped_steps=… max_overlap=…
// Options:
//   --solver S     accelerated (polyhedral_jet_config's, default) | nlgs (plain NLGS) | automatic |
//                  fixed (NLGS in detection order) | spheres (the grains' volume-equivalent
//                  spheres at the same places, sphere world) | rigid-spheres (the same in a world
//                  with polyhedra: the cost of the general records)
//   --seeds N --first S   seeds S .. S+N−1 (default 1 seed from 1)
//   --trace k      a `# trace` line every k steps: KE / Σ m g H_deposit, contacts, sweeps, steps at
//                  the sweep cap, solve and detection seconds, largest v Δt and |ω| r_bound Δt / r_min
//   --probe n      at step n, the solve's error after 10·2^j sweeps from the same state (j = 0..10)
//   --order-seed K the solver's shuffle seed (another round-off path through the same settling)
//   --cv X --vertices V --dt S --tolerance X --relaxation W --depth M --period P
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include <moreau/jet.hpp>
#include <moreau/solvers.hpp>

namespace {

namespace jet = moreau::jet;

struct options {
  int seeds = 1, first = 1, trace = 0, vertices = 20, probe = 0, depth = 0, period = 0, order_seed = 0;
  double cv = 0.05, dt = 0, tolerance = 0, relaxation = 0;
  std::string solver = "accelerated";
};

struct automatic_config : jet::polyhedral_jet_config {
  using solver = moreau::solvers::automatic<>;
};
struct plain_config : jet::polyhedral_jet_config {
  using solver = moreau::solvers::nonlinear_gauss_seidel<>;
};
struct fixed_order_config : jet::polyhedral_jet_config {
  using solver =
      moreau::solvers::nonlinear_gauss_seidel<moreau::solvers::criteria::qm16, moreau::solvers::order::fixed>;
};

template <class config, class world_config = config> void settle_one(const options& o, std::uint64_t seed) {
  jet::jet_parameters p;
  p.standoff = 10e-3;
  p.abrasive_volume_ratio = o.cv;
  p.grains.vertex_count = o.vertices;
  p.seed = seed;
  if (o.dt > 0) p.settle_time_step = o.dt;
  if (o.tolerance > 0) p.tolerance = o.tolerance;
  jet::jet_run run = jet::start_run(p);
  const jet::jet_seeds seeds(p.seed);
  const jet::sample_draw draw = jet::draw_sample<config>(run, seeds);
  using settling_world = moreau::world<jet::settling_config<world_config>>;
  auto definition = jet::jet_definition<settling_world>(p, seeds.solver);
  if (o.relaxation > 0) definition.solver.relaxation = o.relaxation;
  if (o.order_seed > 0) definition.solver.seed = std::uint64_t(o.order_seed);
  if constexpr (requires { definition.solver.depth; })
    if (o.depth > 0) definition.solver.depth = o.depth;
  if constexpr (requires { definition.solver.period; })
    if (o.period > 0) definition.solver.period = o.period;
  settling_world w{definition};
  const jet::jet_materials materials = jet::add_jet_materials(w, p);
  (void)jet::add_jet_walls(w, p, draw.deposit.bed_height, materials);
  jet::sample_beads beads;
  if (o.solver ==
      "rigid-spheres") {  // the grains' volume-equivalent spheres at the deposit's places, in a world with polyhedra
    for (std::size_t i = 0; i < draw.radii.size(); ++i) {
      if (std::isnan(draw.deposit.centres[i].x())) continue;
      w.add_body(moreau::shapes::sphere<double>{draw.radii[i]},
                 {.position = draw.deposit.centres[i], .material = materials.settling});
      beads.radii.push_back(draw.radii[i]);
      beads.r_min = std::min(beads.r_min, draw.radii[i]);
    }
  } else {
    beads = jet::add_sample(w, draw, materials.settling);
  }
  std::size_t grains = 0;
  if constexpr (jet::has_grains<world_config>)
    for (std::size_t i = 0; i < w.body_count(); ++i) grains += w.is_polyhedron(i) ? 1 : 0;

  // jet::settle's loop, with the step reports kept for the summary and the trace.
  double weight = 0;
  for (const double im : w.bodies().inverse_mass) weight += 9.81 / im;
  const double energy_scale = weight * draw.deposit.bed_height;
  long sweeps = 0, window_sweeps = 0, contacts = 0;
  int capped = 0, window_capped = 0;
  double overlap = 0, window_solve = 0, window_detect = 0, window_speed = 0, window_spin = 0;
  const auto t0 = std::chrono::steady_clock::now();
  int steps = 0;
  bool settled = false;
  for (; steps < p.settle_max_steps; ++steps) {
    if (o.probe > 0 && steps == o.probe) {
      // The convergence of this step's solve: the error after 10 m sweeps, from the same state.
      for (int m = 1; m <= 1024; m *= 2) {
        settling_world copy = w;
        copy.parameters().solver.max_checks = m;
        copy.parameters().solver.tolerance = 1e-300;
        const moreau::step_report pr = copy.step(p.settle_time_step);
        std::fprintf(stderr, "# probe step=%d sweeps=%d error=%.3e natural_map=%.3e\n", steps, pr.solver.iterations,
                     pr.solver.error, pr.solver.measures.natural_map_error);
      }
    }
    const moreau::step_report r = w.step(p.settle_time_step);
    sweeps += r.solver.iterations;
    window_sweeps += r.solver.iterations;
    capped += r.solver.converged ? 0 : 1;
    window_capped += r.solver.converged ? 0 : 1;
    overlap = std::max(overlap, r.max_interpenetration);
    window_solve += r.solve_seconds;
    window_detect += r.detection_seconds;
    contacts = long(r.contacts);
    const double ke = w.kinetic_energy() / energy_scale;
    // The largest displacements of the window, for the trace only (not in the untraced timing).
    for (std::size_t i = 0; o.trace > 0 && i < w.body_count(); ++i) {
      window_speed = std::max(window_speed, double(w.bodies().velocity[i].norm()) / beads.r_min);
      window_spin =
          std::max(window_spin, double(w.bodies().angular_velocity[i].norm() * w.bounding_radius(i)) / beads.r_min);
    }
    if (o.trace > 0 && (steps + 1) % o.trace == 0) {
      std::fprintf(stderr,
                   "# trace seed=%llu step=%d ke=%.3e contacts=%ld sweeps=%.1f capped=%d solve_s=%.3f detect_s=%.3f "
                   "v_dt_per_rmin=%.4f spin_dt_per_rmin=%.4f\n",
                   static_cast<unsigned long long>(seed), steps + 1, ke, contacts, double(window_sweeps) / o.trace,
                   window_capped, window_solve, window_detect, window_speed * p.settle_time_step,
                   window_spin * p.settle_time_step);
      window_speed = window_spin = 0;
      window_sweeps = window_capped = 0;
      window_solve = window_detect = 0;
    }
    if (steps > 10 && ke < p.settle_energy_ratio) {
      settled = true;
      ++steps;
      break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double bead_volume = 0;
  for (const double r : beads.radii) bead_volume += moreau::shapes::sphere<double>{r}.volume();
  const double height = jet::sample_top(w);
  std::printf(
      "bench=polyhedral_settle solver=%s seed=%llu bodies=%zu grains=%zu steps=%d settled=%s seconds=%.2f phi=%.4f "
      "height_mm=%.4f sweeps_per_step=%.1f capped_steps=%d max_overlap=%.4f\n",
      o.solver.c_str(), static_cast<unsigned long long>(seed), w.body_count(), grains, steps, settled ? "yes" : "no",
      seconds, bead_volume / (run.canon_area * height), height * 1e3, double(sweeps) / std::max(1, steps), capped,
      overlap);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view flag = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (flag == "--solver")
      o.solver = argv[i + 1];
    else if (flag == "--seeds")
      o.seeds = int(v);
    else if (flag == "--first")
      o.first = int(v);
    else if (flag == "--trace")
      o.trace = int(v);
    else if (flag == "--probe")
      o.probe = int(v);
    else if (flag == "--cv")
      o.cv = v;
    else if (flag == "--vertices")
      o.vertices = int(v);
    else if (flag == "--dt")
      o.dt = v;
    else if (flag == "--tolerance")
      o.tolerance = v;
    else if (flag == "--relaxation")
      o.relaxation = v;
    else if (flag == "--depth")
      o.depth = int(v);
    else if (flag == "--period")
      o.period = int(v);
    else if (flag == "--order-seed")
      o.order_seed = int(v);
    else {
      std::fprintf(stderr, "bench_polyhedral_settle: unknown option '%s'\n", argv[i]);
      return 2;
    }
  }
  for (int s = 0; s < o.seeds; ++s) {
    const auto seed = std::uint64_t(o.first + s);
    if (o.solver == "accelerated")
      settle_one<jet::polyhedral_jet_config>(o, seed);
    else if (o.solver == "nlgs")
      settle_one<plain_config>(o, seed);
    else if (o.solver == "automatic")
      settle_one<automatic_config>(o, seed);
    else if (o.solver == "fixed")
      settle_one<fixed_order_config>(o, seed);
    else if (o.solver == "spheres")
      settle_one<jet::polyhedral_jet_config, jet::jet_config>(o, seed);
    else if (o.solver == "rigid-spheres")
      settle_one<plain_config>(o, seed);
    else {
      std::fprintf(stderr, "bench_polyhedral_settle: unknown solver '%s'\n", o.solver.c_str());
      return 2;
    }
  }
  return 0;
}
