// SPDX-License-Identifier: MIT
// Error against work on the FCLIB problems (Acary et al. 2014): block NLGS (stored Delassus,
// Alart–Curnier local solver) from r = 0 to the Siconos natural-map error (MODEL.md §4.4a)
// tol = 1e-2 … 1e-8, one line per (file, tol):
//   case=<file> solver=block_nlgs tol=… error=… iterations=… wall_s=… converged=… check_s=…
// The error is checked after every sweep (sweeps_per_check = 1), so `iterations` is the exact
// sweep count; wall_s includes those checks (check_s: their time in the last run).
// Usage: fclib_work_precision [folder|file…]
// (default: MOREAU_SHARED_DIR/fclib). wall_s is the best of `repeats` runs.
#include <cstdio>

#if defined(MOREAU_HAS_HDF5)

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <moreau/io/fclib.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>

#include "common/fclib_inputs.hpp"

int main(int argc, char** argv) {
  using solver_type = moreau::solvers::block_gauss_seidel<moreau::solvers::criteria::natural_map,
                                                          moreau::solvers::order::fixed>;
  const std::vector<std::filesystem::path> files = moreau::bench::fclib_inputs(argc, argv);
  if (files.empty()) {
    std::printf("fclib_work_precision: no .hdf5 files given or found\n");
    return 1;
  }
  constexpr int repeats = 5;
  for (const auto& file : files) {
    const moreau::io::fclib_problem data = moreau::io::read_fclib(file);
    for (const double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
      solver_type solver;
      solver_type::parameters params;
      params.tolerance = tol;
      params.sweeps_per_check = 1;
      params.max_checks = 100000;
      moreau::solve_report report;
      double best = 1e300;
      for (int k = 0; k < repeats; ++k) {
        Eigen::VectorXd r;
        const auto t0 = std::chrono::steady_clock::now();
        report = solver.solve(data.problem, r, params);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::printf("case=%s solver=block_nlgs tol=%.0e error=%.3e iterations=%d wall_s=%.6f converged=%d check_s=%.6f\n",
                  file.filename().string().c_str(), tol, report.error, report.iterations, best, int(report.converged),
                  report.check_seconds);
    }
  }
  return 0;
}

#else  // !MOREAU_HAS_HDF5

int main() {
  std::printf("fclib_work_precision: built without HDF5\n");
  return 0;
}

#endif
