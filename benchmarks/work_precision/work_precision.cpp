// SPDX-License-Identifier: MIT
// Work-precision runs: error against wall time for reference problems with a known answer,
// sweeping Δt, θ, solver tolerance, solver (Gauss–Seidel / Jacobi) and integrator (Moreau–Jean
// against Hertz–Mindlin + velocity Verlet where both apply). One line per run:
//   case=… integrator=… solver=… dt=… theta=… tol=… error=… wall_s=…
// and the same rows in work_precision.csv (written to the working directory), plus
// work_precision.gp and, when gnuplot is on the PATH, work_precision.png: error against wall
// time, log-log, one panel per case and one line per method (integrator, solver, θ). Cases:
//   rolling  — a sphere launched sliding on a plane (μ = 0.2): centre position at T = 2 t*,
//              exact x = v0 t* − μ g t*²/2 + 5/7 v0 (T − t*), t* = 2 v0/(7 μ g).
//   pile     — one cold-start solve of a 300-bead pile settled in a smooth tube:
//              |floor reaction/weight − 1|, for tolerances and both solvers.
//   bounce   — a sphere dropped on a plane with restitution 0.5 (Newton for Moreau–Jean,
//              Tsuji-damped Hertz for Verlet): error of the apex height after the first
//              bounce against e² h0.
//   awj      — the AWJ model on a short column: F and rG against a tiny-Δt, tight-tolerance
//              reference (the dt column holds v0 Δt / r_min there).
//   usage: work_precision [case]   (rolling | pile | bounce | awj; default all)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <moreau/jet.hpp>
#include <moreau/moreau.hpp>

namespace {
using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

std::ofstream csv;
// For the plot: a method is (case, integrator, solver, θ), split by tolerance when it sweeps
// both Δt and the tolerance (one line per tolerance then).
struct method {
  std::string name, integrator, solver;
  double theta, tol;
  bool operator<(const method& o) const {
    return std::tie(name, integrator, solver, theta, tol) < std::tie(o.name, o.integrator, o.solver, o.theta, o.tol);
  }
};
std::set<method> methods;
std::map<method, std::set<double>> steps_of;  // Δt values per method with tol = 0

void row(const char* name, const char* integrator, const char* solver, double dt, double theta, double tol,
         double error, double wall) {
  methods.insert({name, integrator, solver, theta, tol});
  steps_of[{name, integrator, solver, theta, 0.0}].insert(dt);
  std::printf("case=%s integrator=%s solver=%s dt=%.3g theta=%.2f tol=%.1e error=%.3e wall_s=%.4f\n", name, integrator,
              solver, dt, theta, tol, error, wall);
  std::fflush(stdout);
  csv << name << ',' << integrator << ',' << solver << ',' << dt << ',' << theta << ',' << tol << ',' << error << ','
      << wall << '\n';
}

// ---- rolling ------------------------------------------------------------------------
void rolling() {
  const double mu = 0.2, v0 = 1.0, r = 0.01, g = 9.81;
  const double t_star = 2 * v0 / (7 * mu * g), T = 2 * t_star;
  for (const double theta : {0.5, 1.0})
    for (const double dt : {4e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5}) {
      moreau::world<moreau::defaults<double>> w{{.contact_law = {.friction = mu}, .integrator = {.theta = theta}}};
      const auto m = w.add_material({.density = 2500});
      w.add(moreau::boundaries::plane<double>{}, m);
      w.add_body({r}, {.position = {0, 0, r}, .velocity = {v0, 0, 0}, .material = m});
      const auto t0 = clock_type::now();
      moreau::integrate(w, dt, T);
      const double wall = seconds_since(t0);
      const double t = w.time();
      const double exact = v0 * t_star - 0.5 * mu * g * t_star * t_star + 5.0 / 7.0 * v0 * (t - t_star);
      row("rolling", "moreau_jean", "nlgs", dt, theta, 1.666e-4, std::abs(w.bodies().position[0].x() - exact) / exact, wall);
    }
}

// ---- pile ---------------------------------------------------------------------------
// One solve of a settled pile from a cold start (positions of a pile settled once, velocities
// zero): the floor reaction against the weight, for a sweep of tolerances and both solvers.
template <class W> moreau::wall_handle build_pile(W& w) {
  const auto grain = w.add_material({.density = 2500});
  const auto tube = w.add_material({.density = 2500});
  w.set_interaction(grain, tube, {.friction = 0.0, .restitution = 0.0});
  const auto floor = w.add(moreau::boundaries::plane<double>{}, grain);
  const double R = 0.01, r_min = 0.0006, r_max = 0.0012;
  w.add(moreau::boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = R, .length = 0.2}, tube);
  moreau::split_mix64 rng(7);
  const double spacing = 2 * r_max + 2e-5;
  int placed = 0;
  for (int layer = 0; placed < 300; ++layer)
    for (int i = -10; i <= 10 && placed < 300; ++i)
      for (int j = -10; j <= 10 && placed < 300; ++j) {
        const double shift = (layer % 2) * spacing / 2;
        const moreau::vec3<double> x{i * spacing + shift, j * spacing + shift, r_max + 1e-5 + layer * spacing};
        if (std::hypot(x.x(), x.y()) > R - r_max - 1e-5) continue;
        w.add_body({r_min + (r_max - r_min) * rng.uniform()}, {.position = x, .material = grain});
        ++placed;
      }
  return floor;
}
struct jacobi_config : moreau::defaults<double> {
  using solver = moreau::solvers::projected_jacobi<>;
};
template <class Config>
void pile_solve(const std::vector<moreau::vec3<double>>& settled, const char* solver_name, double tol, double relaxation) {
  moreau::world<Config> w{{.contact_law = {.friction = 0.4},
                           .solver = {.tolerance = tol, .sweeps_per_check = 10, .max_checks = 20000,
                                      .relaxation = relaxation}}};
  const auto floor = build_pile(w);
  for (std::size_t i = 0; i < settled.size(); ++i) w.bodies().position[i] = settled[i];
  double weight = 0;
  for (double im : w.bodies().inverse_mass) weight += 9.81 / im;
  const auto t0 = clock_type::now();
  w.step(5e-4);
  const double wall = seconds_since(t0);
  row("pile", "moreau_jean", solver_name, 5e-4, 0.5, tol, std::abs(w.wall_reaction(floor).z() / weight - 1), wall);
}
void pile() {
  moreau::world<moreau::defaults<double>> settle{
      {.contact_law = {.friction = 0.4}, .solver = {.tolerance = 1e-3, .sweeps_per_check = 10, .max_checks = 500}}};
  build_pile(settle);
  moreau::integrate(settle, 5e-4, 0.3);
  settle.parameters().solver.tolerance = 1e-6;
  moreau::integrate(settle, 5e-4, 0.32);
  for (const double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) pile_solve<moreau::defaults<double>>(settle.bodies().position, "nlgs", tol, 1.0);
  for (const double tol : {1e-2, 1e-3, 1e-4}) pile_solve<jacobi_config>(settle.bodies().position, "jacobi", tol, 0.5);
}

// ---- bounce -------------------------------------------------------------------------
struct hertz_verlet : moreau::defaults<double> {
  using contact_law = moreau::contact::hertz_mindlin;
  using integrator = moreau::integrators::velocity_verlet;
};
template <class Config, class Law>
double apex_after_bounce(const Law& law, double dt, double h0, double r) {
  moreau::world<Config> w{{.contact_law = law}};
  const auto m = w.add_material({.density = 2500});
  w.set_interaction(m, m, {.friction = 0.0, .restitution = 0.5});
  w.add(moreau::boundaries::plane<double>{}, m);
  w.add_body({r}, {.position = {0, 0, r + h0}, .material = m});
  bool bounced = false;
  double apex = 0;
  for (long k = 0; k < 100000000; ++k) {
    w.step(dt);
    const double vz = w.bodies().velocity[0].z();
    if (!bounced && vz > 0) bounced = true;
    if (bounced) {
      apex = std::max(apex, w.bodies().position[0].z() - r);
      if (vz < 0) break;
    }
  }
  return apex;
}
void bounce() {
  const double h0 = 1e-3, r = 5e-4, exact = 0.25 * h0;
  for (const double dt : {1e-3, 3e-4, 1e-4, 3e-5, 1e-5}) {
    const auto t0 = clock_type::now();
    const double apex = apex_after_bounce<moreau::defaults<double>>(
        moreau::contact::signorini_coulomb::parameters{.friction = 0.0, .restitution = 0.5,
                                                       .form = moreau::contact::impact::newton},
        dt, h0, r);
    row("bounce", "moreau_jean", "nlgs", dt, 0.5, 1.666e-4, std::abs(apex - exact) / exact, seconds_since(t0));
  }
  const moreau::contact::hertz_mindlin::parameters hm{.young_modulus = 1e8, .friction = 0.0, .restitution = 0.5};
  const double t_rayleigh = moreau::contact::hertz_mindlin::critical_time_step(hm, 0, r, 2500);
  for (const double fraction : {0.5, 0.2, 0.1, 0.05}) {
    const auto t0 = clock_type::now();
    const double apex = apex_after_bounce<hertz_verlet>(hm, fraction * t_rayleigh, h0, r);
    row("bounce", "velocity_verlet", "hertz_mindlin", fraction * t_rayleigh, 0.0, 0.0, std::abs(apex - exact) / exact,
        seconds_since(t0));
  }
}
// ---- awj ----------------------------------------------------------------------------
// The AWJ model (a 2.5 mm column at h = 2 mm, so a sweep stays within minutes): F and rG
// against a reference run at v0 Δt = 0.005 r_min and tolerance 1e-5. error = max of the two
// relative errors.
void awj() {
  moreau::jet::jet_parameters p;
  p.column_height = 2.5e-3;
  p.standoff = 2e-3;
  p.sweeps_per_check = 10;
  const auto solve = [&](double fraction, double tol, double& wall) {
    moreau::jet::jet_parameters q = p;
    q.displacement_fraction = fraction;
    q.tolerance = tol;
    const auto t0 = clock_type::now();
    const auto run = moreau::jet::run_jet(q);
    const auto r = moreau::jet::analyze(run);
    wall = seconds_since(t0);
    return std::pair{r.profile.mean_force, r.fit.gaussian_radius};
  };
  double wall = 0;
  const auto [f_ref, rg_ref] = solve(0.005, 1e-5, wall);
  std::printf("# awj reference: F = %.4f N, rG = %.5f mm (%.1f s)\n", f_ref, rg_ref * 1e3, wall);
  for (const double tol : {1e-3, 1.666e-4})
    for (const double fraction : {0.08, 0.04, 0.02, 0.01}) {
      const auto [f, rg] = solve(fraction, tol, wall);
      const double error = std::max(std::abs(f / f_ref - 1), std::abs(rg / rg_ref - 1));
      row("awj", "moreau_jean", "nlgs", fraction, 0.5, tol, error, wall);
    }
}
}  // namespace

// work_precision.gp: a 2×2 multiplot, one log-log panel per case (wall times below 1 µs are
// drawn at 1 µs). Rendered when gnuplot is present.
void write_plot() {
  std::set<std::string> cases;
  std::set<method> lines;
  for (const auto& m : methods) {
    cases.insert(m.name);
    method key = m;
    key.tol = 0;
    // One Δt: the line runs over the tolerances; several: one line per tolerance.
    key.tol = steps_of[key].size() <= 1 ? -1 : m.tol;
    lines.insert(key);
  }
  const auto label = [](std::string text) {  // no enhanced-text subscripts from '_'
    for (char& c : text) if (c == '_') c = ' ';
    return text;
  };
  std::ofstream gp("work_precision.gp");
  gp << "set terminal pngcairo size 1400,1000 font ',10'\nset output 'work_precision.png'\n"
        "set datafile separator ','\nset logscale xy\nset format xy '10^{%L}'\nset grid\nset key bottom left\n"
        "set xlabel 'wall time [s]'\nset ylabel 'error'\nset multiplot layout 2,2\n";
  for (const auto& c : cases) {
    gp << "set title '" << c << "'\nplot";
    const char* separator = " ";
    for (const auto& m : lines) {
      if (m.name != c) continue;
      gp << separator << "'work_precision.csv' every ::1 using (strcol(1) eq '" << m.name << "' && strcol(2) eq '"
         << m.integrator << "' && strcol(3) eq '" << m.solver << "' && abs($5 - " << m.theta << ") < 1e-9";
      if (m.tol > 0) gp << " && abs($6/" << m.tol << " - 1) < 1e-6";
      gp << " ? ($8 > 1e-6 ? $8 : 1e-6) : 1/0):7 with linespoints title '" << label(m.integrator) << ", "
         << label(m.solver) << ", theta " << m.theta;
      if (m.tol > 0) gp << ", tol " << m.tol;
      gp << "'";
      separator = ", \\\n    ";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0 && std::system("gnuplot work_precision.gp") == 0)
    std::printf("wrote work_precision.csv, work_precision.gp and work_precision.png\n");
  else
    std::printf("wrote work_precision.csv and work_precision.gp (no gnuplot: no PNG)\n");
}

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  csv.open("work_precision.csv");
  csv << "case,integrator,solver,dt,theta,tol,error,wall_s\n";
  if (which == "all" || which == "rolling") rolling();
  if (which == "all" || which == "bounce") bounce();
  if (which == "all" || which == "pile") pile();
  if (which == "all" || which == "awj") awj();
  csv.close();
  write_plot();
  return 0;
}
