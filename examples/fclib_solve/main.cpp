// SPDX-License-Identifier: MIT
// Solves one FCLIB problem (3-D frictional contact, local or global formulation, HDF5) and
// reports the error exactly as Siconos 4.4's fc3d_compute_error defines it:
//   u = W r + q;  F_α = r_α − Π_Kμ(r_α − (u_α + μ_α ‖u_T,α‖ e_N));
//   error = sqrt(Σ_α ‖F_α‖²) / max(‖q‖, ‖r‖, ‖u‖)   (not divided when that max < DBL_EPSILON),
// Π_Kμ the projection on the Coulomb cone, components (n, t, s) per contact.
//   fclib_solve FILE [--solver automatic|nlgs|nlgs-fixed-point|nlgs-shuffled|admm] [--tol X] [--max-iterations N]
//               [--solution OUT]
// prints  problem=… contacts=… solver=… tol=… iterations=… wall_s=… error=… converged=… finished_by=…
//         admm_iterations=… (finished_by: nlgs or admm, the solver of the returned iterate)
// --solution writes r, one number per line in FCLIB order, for an independent check.
// Needs HDF5: configure with -D MOREAU_ENABLE_HDF5=ON (preset `hdf5`).
#include <cstdio>
#include <cstdlib>
#include <string>

#if defined(MOREAU_HAS_HDF5)

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include <moreau/io/fclib.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/automatic.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>

namespace {
[[noreturn]] void fail(const std::string& m) {
  std::fprintf(stderr, "fclib_solve: %s\nusage: fclib_solve FILE [--solver automatic|nlgs|nlgs-fixed-point|nlgs-shuffled|admm] [--tol X] "
                       "[--max-iterations N] [--solution OUT]\n", m.c_str());
  std::exit(2);
}
double number(const std::string& flag, const char* text, double min, double max) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= min && v <= max))
    fail(flag + ": '" + text + "' must be a number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

template <class Solver> void limit(typename Solver::parameters& params, int max_iterations, moreau::solvers::local_method method) {
  if constexpr (std::is_same_v<Solver, moreau::solvers::admm>) {
    params.max_iterations = max_iterations;
  } else {
    params.sweeps_per_check = 1;
    params.max_checks = max_iterations;
    params.local.method = method;
  }
}

template <class Solver>
int run(const moreau::io::fclib_problem& data, const std::string& file, const std::string& name, double tol,
        int max_iterations, const std::string& solution, moreau::solvers::local_method method) {
  Solver solver;
  typename Solver::parameters params;
  params.tolerance = tol;
  limit<Solver>(params, max_iterations, method);
  Eigen::VectorXd r;
  const auto t0 = std::chrono::steady_clock::now();
  const auto report = solver.solve(data.problem, r, params);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double error = moreau::solvers::natural_map_error(data.problem, r);
  std::printf("problem=%s contacts=%zu solver=%s tol=%.1e iterations=%d wall_s=%.6f error=%.6e converged=%s "
              "finished_by=%s admm_iterations=%d\n",
              std::filesystem::path(file).filename().string().c_str(), data.problem.contact_count(), name.c_str(), tol,
              report.iterations, wall, error, report.converged ? "yes" : "no", moreau::to_text(report.finished_by),
              report.admm_iterations);
  if (!solution.empty()) {
    std::ofstream out(solution);
    if (!out) fail("cannot write " + solution);
    out.precision(17);
    for (Eigen::Index i = 0; i < r.size(); ++i) out << r[i] << '\n';
  }
  return report.converged ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) fail("an FCLIB file is required");
  std::string file, solver = "automatic", solution;
  double tol = 1e-6;
  int max_iterations = 10000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "--solver") solver = value();
    else if (a == "--tol") tol = number(a, value(), 1e-16, 1);
    else if (a == "--max-iterations") max_iterations = int(number(a, value(), 1, 1e8));
    else if (a == "--solution") solution = value();
    else if (!a.empty() && a[0] == '-') fail("unknown option '" + a + "'");
    else file = a;
  }
  try {
    const auto data = moreau::io::read_fclib(file);
    using namespace moreau::solvers;
    if (solver == "nlgs")
      return run<block_gauss_seidel<criteria::natural_map, order::fixed>>(data, file, solver, tol, max_iterations,
                                                                          solution, local_method::alart_curnier_newton);
    if (solver == "nlgs-fixed-point")
      return run<block_gauss_seidel<criteria::natural_map, order::fixed>>(data, file, solver, tol, max_iterations,
                                                                          solution, local_method::projected_fixed_point);
    if (solver == "nlgs-shuffled")
      return run<block_gauss_seidel<criteria::natural_map, order::shuffled>>(
          data, file, solver, tol, max_iterations, solution, local_method::alart_curnier_newton);
    if (solver == "automatic")
      return run<stored_automatic<>>(data, file, solver, tol, max_iterations, solution, local_method::alart_curnier_newton);
    if (solver == "admm")
      return run<admm>(data, file, solver, tol, max_iterations, solution, local_method::alart_curnier_newton);
    fail("--solver: '" + solver + "' is not one of nlgs, nlgs-fixed-point, nlgs-shuffled, admm, automatic");
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "fclib_solve: %s\n", e.what());
    return 2;
  }
}

#else

int main() {
  std::printf("fclib_solve: built without HDF5 (configure with -D MOREAU_ENABLE_HDF5=ON, preset hdf5)\n");
  return 0;
}

#endif
